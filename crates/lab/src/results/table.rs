//! Reading result tables: a CSV file read whole with its header index and the file line of
//! every record ([`Table::read`]) or record by record ([`Table::stream`]), and typed cells
//! whose errors name the file, the line and the column.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// What is wrong with a results file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReadProblem {
    /// The file cannot be read.
    #[error("cannot read: {0}")]
    Unreadable(String),
    /// The CSV parser refused the file.
    #[error("{0}")]
    Csv(String),
    /// The JSON parser refused the file.
    #[error("{0}")]
    Json(String),
    /// The file has no header line.
    #[error("empty file: no header")]
    NoHeader,
    /// A record's field count differs from the header's.
    #[error("{found} fields where the header has {expected}")]
    FieldCount {
        /// Fields in the record.
        found: u64,
        /// Fields in the header.
        expected: u64,
    },
    /// The directory holds another command's result: a study's or a sweep's, whose pages and
    /// files are their own.
    #[error("{0}")]
    OtherKind(&'static str),
    /// A column (or JSON field) the file must have is missing.
    #[error("no column `{0}`")]
    MissingColumn(String),
    /// A JSON field the file must have is missing or of the wrong type.
    #[error("no `{0}`")]
    MissingField(String),
    /// A cell that does not parse as its column's type.
    #[error("column `{column}`: `{value}` is not a valid value")]
    BadValue {
        /// The column.
        column: String,
        /// The cell.
        value: String,
    },
    /// A number that is infinite or NaN.
    #[error("column `{column}`: {value} is not finite")]
    NotFinite {
        /// The column.
        column: String,
        /// The value.
        value: f64,
    },
    /// A cell outside its column's set of values.
    #[error("column `{column}`: `{value}` is not {expected}")]
    NotOneOf {
        /// The column.
        column: String,
        /// The cell.
        value: String,
        /// What it may be, in words.
        expected: &'static str,
    },
    /// A file that must have rows has none.
    #[error("no {0}")]
    NoRows(&'static str),
    /// A row names a policy that `policies.csv` does not have.
    #[error("policy {0} is not in policies.csv")]
    UnknownPolicy(u32),
    /// Policies out of order.
    #[error("policy {found} where {expected} was expected")]
    PolicyOrder {
        /// The number read.
        found: u32,
        /// The number expected.
        expected: u32,
    },
    /// Another file's policies differ from those of `policies.csv`.
    #[error("policies {found:?} differ from those of policies.csv {expected:?}")]
    PolicySets {
        /// The policies of this file.
        found: Vec<u32>,
        /// Those of `policies.csv`.
        expected: Vec<u32>,
    },
    /// A manifest's configuration that `--config` would refuse: the key, its value and why.
    #[error("configuration refused as `--config` would refuse it: {0}")]
    Config(String),
    /// A value that contradicts another of the same file or of another file of the result
    /// (the writer never writes it): what and where, in words.
    #[error("{0}")]
    Inconsistent(String),
    /// The header differs from the one this version writes.
    #[error("header `{found}` differs from `{expected}`")]
    Header {
        /// The header read.
        found: String,
        /// The header written by this version.
        expected: String,
    },
}

/// A results file that cannot be read: which file, which line (when known), and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{}: {problem}", file.display(), line.map_or(String::new(), |l| format!(": line {l}")))]
pub struct ReadError {
    /// The file.
    pub file: PathBuf,
    /// The 1-based line of the file, when the error is on one line.
    pub line: Option<u64>,
    /// What is wrong.
    pub problem: ReadProblem,
}

impl ReadError {
    /// An error in `file` (at `line`).
    pub fn new(file: &Path, line: Option<u64>, problem: ReadProblem) -> ReadError {
        ReadError {
            file: file.to_path_buf(),
            line,
            problem,
        }
    }
}

/// Reads a whole file as text.
pub fn read_text(path: &Path) -> Result<String, ReadError> {
    std::fs::read_to_string(path)
        .map_err(|e| ReadError::new(path, None, ReadProblem::Unreadable(e.to_string())))
}

/// Parses a JSON file into `T`, errors with the line.
pub fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, ReadError> {
    let text = read_text(path)?;
    serde_json::from_str(&text).map_err(|e| {
        ReadError::new(
            path,
            Some(e.line() as u64),
            ReadProblem::Json(e.to_string()),
        )
    })
}

/// A CSV table read whole, with its header index and the file line of every record.
#[derive(Debug, Clone)]
pub struct Table {
    path: PathBuf,
    header: Vec<String>,
    index: HashMap<String, usize>,
    rows: Vec<(u64, csv::StringRecord)>,
}

impl Table {
    /// Reads `path`, refusing a file without a header or with a ragged record.
    pub fn read(path: &Path) -> Result<Table, ReadError> {
        let text = read_text(path)?;
        let mut r = csv::ReaderBuilder::new().from_reader(text.as_bytes());
        let line_of = |e: &csv::Error| e.position().map(|p| p.line());
        let headers = r
            .headers()
            .map_err(|e| {
                ReadError::new(
                    path,
                    line_of(&e).or(Some(1)),
                    ReadProblem::Csv(e.to_string()),
                )
            })?
            .clone();
        if headers.is_empty() || (headers.len() == 1 && headers[0].is_empty()) {
            return Err(ReadError::new(path, Some(1), ReadProblem::NoHeader));
        }
        let header: Vec<String> = headers.iter().map(String::from).collect();
        let index = header
            .iter()
            .enumerate()
            .map(|(i, h)| (h.clone(), i))
            .collect();
        let mut rows = Vec::new();
        for rec in r.records() {
            let rec = rec.map_err(|e| ReadError::new(path, line_of(&e), csv_problem(&e)))?;
            let line = rec.position().map_or(0, |p| p.line());
            rows.push((line, rec));
        }
        Ok(Table {
            path: path.to_path_buf(),
            header,
            index,
            rows,
        })
    }

    /// Opens `path` for reading record by record ([`Rows::next`]): the header is read and
    /// checked as [`Table::read`] does, the records are not (a file of millions of rows is
    /// validated without holding it).
    pub fn stream(path: &Path) -> Result<Rows, ReadError> {
        let file = std::fs::File::open(path)
            .map_err(|e| ReadError::new(path, None, ReadProblem::Unreadable(e.to_string())))?;
        let mut reader = csv::ReaderBuilder::new().from_reader(std::io::BufReader::new(file));
        let headers = reader
            .headers()
            .map_err(|e| ReadError::new(path, csv_line(&e).or(Some(1)), csv_problem(&e)))?
            .clone();
        if headers.is_empty() || (headers.len() == 1 && headers[0].is_empty()) {
            return Err(ReadError::new(path, Some(1), ReadProblem::NoHeader));
        }
        let header: Vec<String> = headers.iter().map(String::from).collect();
        let index = header
            .iter()
            .enumerate()
            .map(|(i, h)| (h.clone(), i))
            .collect();
        Ok(Rows {
            table: Table {
                path: path.to_path_buf(),
                header,
                index,
                rows: Vec::new(),
            },
            reader,
            record: csv::StringRecord::new(),
        })
    }

    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The header's columns.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// The records with their file lines.
    pub fn rows(&self) -> &[(u64, csv::StringRecord)] {
        &self.rows
    }

    /// Refuses a header other than `expected` (the columns this version writes).
    pub fn expect_header(&self, expected: &[String]) -> Result<(), ReadError> {
        if self.header != expected {
            return Err(ReadError::new(
                &self.path,
                Some(1),
                ReadProblem::Header {
                    found: self.header.join(","),
                    expected: expected.join(","),
                },
            ));
        }
        Ok(())
    }

    /// The index of column `name`.
    pub fn col(&self, name: &str) -> Result<usize, ReadError> {
        self.index.get(name).copied().ok_or_else(|| {
            ReadError::new(
                &self.path,
                Some(1),
                ReadProblem::MissingColumn(name.to_string()),
            )
        })
    }

    /// An error at `line`.
    pub fn err(&self, line: u64, problem: ReadProblem) -> ReadError {
        ReadError::new(&self.path, Some(line), problem)
    }

    /// The text of a cell (empty when missing).
    pub fn text<'r>(&self, rec: &'r csv::StringRecord, col: usize) -> &'r str {
        rec.get(col).unwrap_or("")
    }

    /// A cell parsed as `T`; `what` names the column in errors.
    pub fn parse<T: std::str::FromStr>(
        &self,
        line: u64,
        rec: &csv::StringRecord,
        col: usize,
        what: &str,
    ) -> Result<T, ReadError> {
        let s = self.text(rec, col);
        s.trim().parse().map_err(|_| {
            self.err(
                line,
                ReadProblem::BadValue {
                    column: what.to_string(),
                    value: s.to_string(),
                },
            )
        })
    }

    /// A finite number.
    pub fn f64(
        &self,
        line: u64,
        rec: &csv::StringRecord,
        col: usize,
        what: &str,
    ) -> Result<f64, ReadError> {
        let v: f64 = self.parse(line, rec, col, what)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(
                line,
                ReadProblem::NotFinite {
                    column: what.to_string(),
                    value: v,
                },
            ))
        }
    }

    /// A finite number, or `None` for an empty cell.
    pub fn opt_f64(
        &self,
        line: u64,
        rec: &csv::StringRecord,
        col: usize,
        what: &str,
    ) -> Result<Option<f64>, ReadError> {
        match self.text(rec, col).trim() {
            "" => Ok(None),
            _ => self.f64(line, rec, col, what).map(Some),
        }
    }
}

/// The file line of a CSV error, when it has one.
fn csv_line(e: &csv::Error) -> Option<u64> {
    e.position().map(|p| p.line())
}

/// What a CSV error is: a ragged record, invalid UTF-8 or another refusal of the parser.
fn csv_problem(e: &csv::Error) -> ReadProblem {
    match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => ReadProblem::FieldCount {
            found: *len,
            expected: *expected_len,
        },
        _ => ReadProblem::Csv(e.to_string()),
    }
}

/// A CSV file read record by record ([`Table::stream`]): its header and column index in
/// [`Rows::table`] (whose typed cells and errors serve each record), one record held at a
/// time.
pub struct Rows {
    /// The header and its index (no records).
    pub table: Table,
    reader: csv::Reader<std::io::BufReader<std::fs::File>>,
    record: csv::StringRecord,
}

impl Rows {
    /// The next record's file line, the table (for its typed cells) and the record; `None`
    /// at the end; a ragged or unparsable record is refused with its line.
    #[allow(clippy::should_implement_trait)]
    pub fn next(&mut self) -> Result<Option<(u64, &Table, &csv::StringRecord)>, ReadError> {
        match self.reader.read_record(&mut self.record) {
            Ok(false) => Ok(None),
            Ok(true) => {
                let line = self.record.position().map_or(0, |p| p.line());
                Ok(Some((line, &self.table, &self.record)))
            }
            Err(e) => Err(ReadError::new(
                &self.table.path,
                csv_line(&e),
                csv_problem(&e),
            )),
        }
    }
}

/// The cell of an optional number: empty when `None`.
pub fn opt_cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}
