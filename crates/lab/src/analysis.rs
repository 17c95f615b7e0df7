//! `entrobot analyze`: information measures of the discrete columns of any CSV or TSV file —
//! entrobot's own `learning.csv` or behavioural data from elsewhere. Labels of any kind are
//! mapped to symbols in order of first appearance; a run column splits the rows into an
//! ensemble of independent runs (counts pool over runs; windows never cross between runs).

use std::collections::BTreeMap;
use std::path::Path;

use entrobot_info::{self as info, Ensemble, Estimator, SymbolMap};
use serde::Serialize;

/// A column with more distinct values than this, all numbers, is taken for a continuous
/// measurement rather than labels.
pub const MAX_LABELS: usize = 1000;

/// What to compute.
#[derive(Debug, Clone)]
pub struct AnalysisOptions {
    /// Columns to analyse; empty: every column that holds labels (not the run column).
    pub columns: Vec<String>,
    /// A column whose value names the run each row belongs to.
    pub run_column: Option<String>,
    /// Block entropies `H(1) … H(max_block)`.
    pub max_block: usize,
    /// History `k` of the entropy rate, active information, excess entropy and transfer
    /// entropy.
    pub history: usize,
    /// The entropy estimators to report (every one when empty).
    pub estimators: Vec<Estimator>,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            columns: Vec::new(),
            run_column: None,
            max_block: 4,
            history: 1,
            estimators: Vec::new(),
        }
    }
}

/// The name of an estimator on the command line and in JSON keys (`plugin`, `miller_madow`, …).
pub fn estimator_name(e: Estimator) -> &'static str {
    match e {
        Estimator::PlugIn => "plugin",
        Estimator::MillerMadow => "miller_madow",
        Estimator::Jackknife => "jackknife",
        Estimator::ChaoShen => "chao_shen",
        Estimator::Grassberger => "grassberger",
        Estimator::Grassberger1988 => "grassberger1988",
        Estimator::Zhang => "zhang",
        Estimator::Shrinkage => "shrinkage",
        Estimator::Nsb => "nsb",
        _ => "other",
    }
}

/// The estimator named `name` (`-` and `_` alike: `miller-madow` = `miller_madow`).
pub fn parse_estimator(name: &str) -> Option<Estimator> {
    let n = name.replace('-', "_");
    Estimator::ALL.into_iter().find(|&e| estimator_name(e) == n)
}

/// The measures of one column, in bits.
#[derive(Debug, Clone, Serialize)]
pub struct ColumnReport {
    /// Number of distinct labels.
    pub alphabet: usize,
    /// The labels, in symbol order.
    pub labels: Vec<String>,
    /// `H(X)` by each estimator.
    pub entropy: BTreeMap<&'static str, f64>,
    /// `H(1) … H(L)` over overlapping windows.
    pub block_entropy: Vec<f64>,
    /// `H(x_t | x^(k)_{t−1})`.
    pub entropy_rate: f64,
    /// `I(x^(k)_{t−1}; x_t)`.
    pub active_information: f64,
    /// `I(past k; future k)`.
    pub excess_entropy: f64,
}

/// The measures of an ordered pair of columns `a -> b`, in bits.
#[derive(Debug, Clone, Serialize)]
pub struct PairReport {
    /// `I(a; b)`.
    pub mutual_information: f64,
    /// `H(b | a)`.
    pub conditional_entropy: f64,
    /// Transfer entropy from `a` to `b` with target history `k`.
    pub transfer_entropy: f64,
}

/// The analysis of a file.
#[derive(Debug, Clone, Serialize)]
pub struct Analysis {
    /// Data rows read.
    pub rows: usize,
    /// Runs of the ensemble (1 without a run column).
    pub runs: usize,
    /// The history `k` used.
    pub history: usize,
    /// Per column, in the order analysed.
    pub columns: BTreeMap<String, ColumnReport>,
    /// Per ordered pair `a->b`.
    pub pairs: BTreeMap<String, PairReport>,
    /// Columns left out because they hold continuous numbers, not labels.
    pub skipped: Vec<String>,
    /// Column order as analysed (the maps above are sorted by name).
    pub order: Vec<String>,
}

/// Input that cannot be analysed; the message (one line) says what and where.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    /// The file cannot be read.
    #[error("cannot read {file}: {error}")]
    Read {
        /// The file.
        file: String,
        /// The I/O error.
        error: std::io::Error,
    },
    /// A row that is not CSV/TSV with the header's fields, or not UTF-8.
    #[error("{file}:{line}: {what}")]
    Csv {
        /// The file.
        file: String,
        /// The line, from 1 (0 if unknown).
        line: u64,
        /// What is wrong.
        what: String,
    },
    /// No header row.
    #[error("{file}: empty file: no header row")]
    Empty {
        /// The file.
        file: String,
    },
    /// A header and no data.
    #[error("{file}: no data rows below the header")]
    NoRows {
        /// The file.
        file: String,
    },
    /// A column asked for that the header does not have.
    #[error("{file}: no column `{name}` (columns: {})", columns.join(", "))]
    NoColumn {
        /// The file.
        file: String,
        /// The column asked for.
        name: String,
        /// The header's columns.
        columns: Vec<String>,
    },
    /// A column asked for that holds continuous numbers, not labels.
    #[error(
        "{file}: column `{name}` holds over {MAX_LABELS} distinct numbers: it looks continuous; analyze takes discrete labels (bin it first)"
    )]
    Continuous {
        /// The file.
        file: String,
        /// The column.
        name: String,
    },
    /// Every column is continuous (or the run column).
    #[error("{file}: no column of discrete labels to analyse")]
    NoLabels {
        /// The file.
        file: String,
    },
    /// A measure the information toolkit refused (a joint space too large, say).
    #[error("{file}: {columns}: {error}")]
    Measure {
        /// The file.
        file: String,
        /// The column (`` `a` ``) or pair (`` `a` -> `b` ``).
        columns: String,
        /// The toolkit's error.
        error: info::InfoError,
    },
}

/// Reads `path` (CSV, or TSV when the name ends in `.tsv` or the header has tabs and no
/// commas) and computes every measure of [`AnalysisOptions`].
pub fn analyze_file(path: &Path, opts: &AnalysisOptions) -> Result<Analysis, AnalysisError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|error| AnalysisError::Read {
        file: file.clone(),
        error,
    })?;
    analyze_bytes(
        &bytes,
        &file,
        path.extension().is_some_and(|e| e == "tsv"),
        opts,
    )
}

/// [`analyze_file`] on the bytes of a file named `file` in messages.
pub fn analyze_bytes(
    bytes: &[u8],
    file: &str,
    tsv: bool,
    opts: &AnalysisOptions,
) -> Result<Analysis, AnalysisError> {
    let first_line = bytes.split(|&b| b == b'\n').next().unwrap_or_default();
    let tabs = tsv || (first_line.contains(&b'\t') && !first_line.contains(&b','));
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(if tabs { b'\t' } else { b',' })
        .from_reader(bytes);
    let header: Vec<String> = match reader.headers() {
        Ok(h) => h.iter().map(|s| s.trim().to_string()).collect(),
        Err(e) => return Err(csv_error(file, &e)),
    };
    if header.is_empty() || header.iter().all(String::is_empty) {
        return Err(AnalysisError::Empty { file: file.into() });
    }
    let mut cells: Vec<Vec<String>> = vec![Vec::new(); header.len()];
    for record in reader.records() {
        let record = record.map_err(|e| csv_error(file, &e))?;
        for (col, value) in cells.iter_mut().zip(record.iter()) {
            col.push(value.trim().to_string());
        }
    }
    let rows = cells[0].len();
    if rows == 0 {
        return Err(AnalysisError::NoRows { file: file.into() });
    }
    let index = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| AnalysisError::NoColumn {
                file: file.into(),
                name: name.into(),
                columns: header.clone(),
            })
    };
    let run_index = opts.run_column.as_deref().map(index).transpose()?;
    let (chosen, mut skipped) = if opts.columns.is_empty() {
        let mut chosen = Vec::new();
        let mut skipped = Vec::new();
        for (i, name) in header.iter().enumerate() {
            if Some(i) == run_index {
                continue;
            }
            if looks_continuous(&cells[i]) {
                skipped.push(name.clone());
            } else {
                chosen.push(i);
            }
        }
        (chosen, skipped)
    } else {
        let mut chosen = Vec::new();
        for name in &opts.columns {
            let i = index(name)?;
            if looks_continuous(&cells[i]) {
                return Err(AnalysisError::Continuous {
                    file: file.into(),
                    name: name.clone(),
                });
            }
            if !chosen.contains(&i) {
                chosen.push(i);
            }
        }
        (chosen, Vec::new())
    };
    skipped.sort();
    if chosen.is_empty() {
        return Err(AnalysisError::NoLabels { file: file.into() });
    }
    // Rows grouped into runs, in order of first appearance of each run label.
    let groups: Vec<Vec<usize>> = match run_index {
        None => vec![(0..rows).collect()],
        Some(r) => {
            let mut map = SymbolMap::new();
            let ids = map.encode_all(cells[r].iter());
            let mut groups = vec![Vec::new(); map.len()];
            for (row, id) in ids.into_iter().enumerate() {
                groups[id as usize].push(row);
            }
            groups
        }
    };
    let symbols: Vec<(String, Vec<String>, Vec<Vec<u32>>)> = chosen
        .iter()
        .map(|&i| {
            let mut map = SymbolMap::new();
            let all = map.encode_all(cells[i].iter());
            let runs = groups
                .iter()
                .map(|g| g.iter().map(|&row| all[row]).collect())
                .collect();
            (header[i].clone(), map.labels().to_vec(), runs)
        })
        .collect();

    let estimators = if opts.estimators.is_empty() {
        Estimator::ALL.to_vec()
    } else {
        opts.estimators.clone()
    };
    let k = opts.history;
    let mut columns = BTreeMap::new();
    for (name, labels, runs) in &symbols {
        let x = ensemble(runs);
        let m = |error| AnalysisError::Measure {
            file: file.into(),
            columns: format!("column `{name}`"),
            error,
        };
        let counts = info::histogram(&x).map_err(m)?;
        let entropy = estimators
            .iter()
            .map(|&e| (estimator_name(e), e.estimate(&counts)))
            .collect();
        columns.insert(
            name.clone(),
            ColumnReport {
                alphabet: labels.len(),
                labels: labels.clone(),
                entropy,
                block_entropy: info::block_entropies(&x, opts.max_block).map_err(m)?,
                entropy_rate: info::entropy_rate(&x, k).map_err(m)?,
                active_information: info::active_information(&x, k).map_err(m)?,
                excess_entropy: info::excess_entropy(&x, k).map_err(m)?,
            },
        );
    }
    let mut pairs = BTreeMap::new();
    for (a, _, ra) in &symbols {
        for (b, _, rb) in &symbols {
            if a == b {
                continue;
            }
            let (xa, xb) = (ensemble(ra), ensemble(rb));
            let m = |error| AnalysisError::Measure {
                file: file.into(),
                columns: format!("columns `{a}` -> `{b}`"),
                error,
            };
            pairs.insert(
                format!("{a}->{b}"),
                PairReport {
                    mutual_information: info::mutual_information(&xa, &xb).map_err(m)?,
                    conditional_entropy: info::conditional_entropy(&xb, &xa).map_err(m)?,
                    transfer_entropy: info::transfer_entropy(&xa, &xb, k).map_err(m)?,
                },
            );
        }
    }
    Ok(Analysis {
        rows,
        runs: groups.len(),
        history: k,
        columns,
        pairs,
        skipped,
        order: symbols.iter().map(|(n, _, _)| n.clone()).collect(),
    })
}

impl Analysis {
    /// `entrobot analyze`'s text for the file named `file`: every value in bits, four
    /// decimals.
    pub fn text(&self, file: &str) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{file}: {} rows, {} run(s); history k = {}; every value in bits",
            self.rows, self.runs, self.history
        );
        if !self.skipped.is_empty() {
            let _ = writeln!(s, "skipped (continuous): {}", self.skipped.join(", "));
        }
        for name in &self.order {
            let c = &self.columns[name];
            let _ = writeln!(s, "\n{name} ({} labels)", c.alphabet);
            let est: Vec<String> = c
                .entropy
                .iter()
                .map(|(k, v)| format!("{k} {v:.4}"))
                .collect();
            let _ = writeln!(s, "  H            {}", est.join(", "));
            let blocks: Vec<String> = c.block_entropy.iter().map(|v| format!("{v:.4}")).collect();
            let _ = writeln!(
                s,
                "  H(1..{})      {}",
                c.block_entropy.len(),
                blocks.join(" ")
            );
            let _ = writeln!(s, "  entropy rate {:.4}", c.entropy_rate);
            let _ = writeln!(s, "  active info  {:.4}", c.active_information);
            let _ = writeln!(s, "  excess       {:.4}", c.excess_entropy);
        }
        if !self.pairs.is_empty() {
            let _ = writeln!(s, "\npair        I(a;b)   H(b|a)   TE(a->b)");
            for (name, p) in &self.pairs {
                let _ = writeln!(
                    s,
                    "{name:<11} {:.4}   {:.4}   {:.4}",
                    p.mutual_information, p.conditional_entropy, p.transfer_entropy
                );
            }
        }
        s
    }
}

fn ensemble(runs: &[Vec<u32>]) -> Ensemble<'_, u32> {
    Ensemble::new(runs.iter().map(Vec::as_slice).collect())
}

/// More than [`MAX_LABELS`] distinct values, all of them numbers.
fn looks_continuous(values: &[String]) -> bool {
    let mut distinct = std::collections::HashSet::new();
    for v in values {
        distinct.insert(v.as_str());
        if distinct.len() > MAX_LABELS {
            return distinct.iter().all(|v| v.parse::<f64>().is_ok())
                && values.iter().all(|v| v.parse::<f64>().is_ok());
        }
    }
    false
}

fn csv_error(file: &str, e: &csv::Error) -> AnalysisError {
    let line = e.position().map(|p| p.line()).unwrap_or(0);
    let what = match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!("{len} fields where the header has {expected_len}"),
        csv::ErrorKind::Utf8 { .. } => "not valid UTF-8 text".to_string(),
        csv::ErrorKind::Io(io) => format!("cannot read: {io}"),
        _ => e.to_string(),
    };
    AnalysisError::Csv {
        file: file.into(),
        line,
        what,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(text: &str, opts: &AnalysisOptions) -> Result<Analysis, AnalysisError> {
        analyze_bytes(text.as_bytes(), "t.csv", false, opts)
    }

    #[test]
    fn labels_and_runs() {
        let text = "run,a,b\n1,x,p\n1,y,q\n1,x,p\n1,y,q\n2,y,q\n2,x,p\n2,y,q\n2,x,p\n";
        let opts = AnalysisOptions {
            run_column: Some("run".into()),
            max_block: 2,
            ..AnalysisOptions::default()
        };
        let a = run(text, &opts).unwrap();
        assert_eq!((a.rows, a.runs), (8, 2));
        let c = &a.columns["a"];
        assert_eq!(c.alphabet, 2);
        assert_eq!(c.entropy["plugin"], 1.0);
        // Period-2 runs: H(2) = 1 (xy and yx), the next symbol is determined by the last.
        assert_eq!(c.block_entropy, vec![1.0, 1.0]);
        assert_eq!(c.entropy_rate, 0.0);
        let p = &a.pairs["a->b"];
        assert_eq!(p.mutual_information, 1.0);
        assert_eq!(p.conditional_entropy, 0.0);
        assert!(a.pairs.contains_key("b->a"));
    }

    #[test]
    fn bad_input_says_what_and_where() {
        let o = AnalysisOptions::default();
        let e = run("", &o).unwrap_err().to_string();
        assert!(e.contains("empty"), "{e}");
        let e = run("a,b\n", &o).unwrap_err().to_string();
        assert!(e.contains("no data rows"), "{e}");
        let e = run("a,b\n1,2\n3\n", &o).unwrap_err().to_string();
        assert!(e.starts_with("t.csv:3:") && e.contains("1 fields"), "{e}");
        let opts = AnalysisOptions {
            columns: vec!["zz".into()],
            ..AnalysisOptions::default()
        };
        let e = run("a,b\n1,2\n", &opts).unwrap_err().to_string();
        assert!(e.contains("no column `zz`") && e.contains("a, b"), "{e}");
        let bad = b"a\nx\n\xff\xfe\n";
        let e = analyze_bytes(bad, "u.csv", false, &o)
            .unwrap_err()
            .to_string();
        assert!(e.contains("UTF-8") && e.starts_with("u.csv:3"), "{e}");
        let mut text = String::from("x\n");
        for i in 0..2000 {
            text.push_str(&format!("{}.5\n", i));
        }
        let opts = AnalysisOptions {
            columns: vec!["x".into()],
            ..AnalysisOptions::default()
        };
        let e = run(&text, &opts).unwrap_err().to_string();
        assert!(e.contains("continuous"), "{e}");
        // Without --column the continuous column is skipped, not an error.
        let text2 = text.replace("x\n", "x,k\n").replace(".5\n", ".5,a\n");
        let a = run(&text2, &AnalysisOptions::default()).unwrap();
        assert_eq!(a.skipped, vec!["x".to_string()]);
    }

    #[test]
    fn estimator_names_round_trip() {
        for e in Estimator::ALL {
            assert_eq!(parse_estimator(estimator_name(e)), Some(e));
        }
        assert_eq!(
            parse_estimator("miller-madow"),
            Some(Estimator::MillerMadow)
        );
        assert_eq!(parse_estimator("nope"), None);
    }
}
