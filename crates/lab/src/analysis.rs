//! `entrobot analyze`: information measures of the discrete columns of any CSV or TSV file —
//! entrobot's own `learning.csv` or behavioural data from elsewhere. Labels of any kind are
//! mapped to symbols in order of first appearance; a run column splits the rows into an
//! ensemble of independent runs (counts pool over runs; windows never cross between runs).

use std::collections::BTreeMap;
use std::path::Path;

use entrobot_info::{self as info, Estimator, SymbolMap};
use serde::Serialize;

mod extended;
mod sampling;
mod text;

use extended::ensemble;
pub use extended::{IntegrationReport, Predictive};
use sampling::{Column, Continuity, continuity, plan_spaces};
pub use sampling::{
    DISTINCT_FRACTION, MAX_LABELS, MIN_DISTINCT_CONTINUOUS, MIN_OBSERVATIONS_PER_STATE, Sampling,
    Undersampled,
};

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
    /// Relative and cross entropy of the label distributions of every ordered pair.
    pub divergence: bool,
    /// Condition columns of a conditional transfer entropy for every ordered pair of the
    /// other columns (none: no conditional TE).
    pub conditions: Vec<String>,
    /// `(past, future)` lengths of a predictive information of every column.
    pub predictive: Option<(usize, usize)>,
    /// Integration and evidence of integration of the analysed columns.
    pub integration: bool,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            columns: Vec::new(),
            run_column: None,
            max_block: 4,
            history: 1,
            estimators: Vec::new(),
            divergence: false,
            conditions: Vec::new(),
            predictive: None,
            integration: false,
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
    /// `I(past; future)` with the lengths asked for (`--past`, `--future`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predictive_information: Option<Predictive>,
    /// The measures above estimated from too few observations for their joint alphabet
    /// (see [`MIN_OBSERVATIONS_PER_STATE`]), by key; `block_entropy` has one entry per block
    /// length (`None`: enough observations).
    pub undersampled: BTreeMap<&'static str, Undersampled>,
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
    /// `D(P ‖ Q)` of the label distributions, `P` of `a`, `Q` of `b` (`--divergence`); `+∞`
    /// (JSON `null`) when `b` never shows a label `a` shows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub relative_entropy: Option<f64>,
    /// Cross entropy `H(P, Q) = −Σ P log2 Q` of the same distributions; `+∞` likewise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cross_entropy: Option<f64>,
    /// Transfer entropy from `a` to `b` given the condition columns (`--condition`), for
    /// pairs of which neither column is a condition.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub conditional_transfer_entropy: Option<f64>,
    /// The measures above estimated from too few observations for their joint alphabet, by
    /// key.
    pub undersampled: BTreeMap<&'static str, Sampling>,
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
    /// The condition columns of the conditional transfer entropies.
    pub conditions: Vec<String>,
    /// The integration of the analysed columns (`--integration`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub integration: Option<IntegrationReport>,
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
        "{file}: column `{name}` holds {why}: it looks continuous; analyze takes discrete labels (bin it first)"
    )]
    Continuous {
        /// The file.
        file: String,
        /// The column.
        name: String,
        /// What makes it look continuous.
        why: String,
    },
    /// Two columns of the header share a name.
    #[error("{file}: the header names column `{name}` twice (fields {first} and {second})")]
    DuplicateColumn {
        /// The file.
        file: String,
        /// The name.
        name: String,
        /// The first field of that name, from 1.
        first: usize,
        /// The second.
        second: usize,
    },
    /// Every column is continuous (or the run column).
    #[error("{file}: no column of discrete labels to analyse")]
    NoLabels {
        /// The file.
        file: String,
    },
    /// A measure of several columns asked for with too few columns, or too many.
    #[error("{file}: {what}")]
    ColumnCount {
        /// The file.
        file: String,
        /// Which measure, and the columns it has.
        what: String,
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
    for (second, name) in header.iter().enumerate() {
        if let Some(first) = header[..second].iter().position(|h| h == name) {
            return Err(AnalysisError::DuplicateColumn {
                file: file.into(),
                name: name.clone(),
                first: first + 1,
                second: second + 1,
            });
        }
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
    let (chosen, mut skipped) = if opts.columns.is_empty() {
        let mut chosen = Vec::new();
        let mut skipped = Vec::new();
        for (i, name) in header.iter().enumerate() {
            if Some(i) == run_index {
                continue;
            }
            if continuity(&cells[i], &groups).is_some() {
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
            // A column asked for by name is analysed unless it cannot be labels: only
            // non-integer numbers do not refuse it (discrete levels such as 0.5, 1.5).
            if let Some(Continuity::Distinct(why)) = continuity(&cells[i], &groups) {
                return Err(AnalysisError::Continuous {
                    file: file.into(),
                    name: name.clone(),
                    why,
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
    // The condition columns: columns of labels, analysed or not (refused as --column's are).
    let mut condition_index = Vec::new();
    for name in &opts.conditions {
        let i = index(name)?;
        if let Some(Continuity::Distinct(why)) = continuity(&cells[i], &groups) {
            return Err(AnalysisError::Continuous {
                file: file.into(),
                name: name.clone(),
                why,
            });
        }
        if !condition_index.contains(&i) {
            condition_index.push(i);
        }
    }
    let count_error = |what: String| AnalysisError::ColumnCount {
        file: file.into(),
        what,
    };
    let free = chosen
        .iter()
        .filter(|i| !condition_index.contains(i))
        .count();
    if !condition_index.is_empty() && free < 2 {
        return Err(count_error(format!(
            "--condition needs two analysed columns besides the conditions; there are {free}"
        )));
    }
    if opts.integration && !(2..=info::INTEGRATION_MAX_VARIABLES).contains(&chosen.len()) {
        return Err(count_error(format!(
            "--integration takes 2 to {} columns (its evidence visits every partitioning of them); there are {}",
            info::INTEGRATION_MAX_VARIABLES,
            chosen.len()
        )));
    }
    let encode = |&i: &usize| -> Column {
        let mut map = SymbolMap::new();
        let all = map.encode_all(cells[i].iter());
        let runs = groups
            .iter()
            .map(|g| g.iter().map(|&row| all[row]).collect())
            .collect();
        (header[i].clone(), map.labels().to_vec(), runs)
    };
    let symbols: Vec<Column> = chosen.iter().map(encode).collect();
    let conditions: Vec<Column> = condition_index.iter().map(encode).collect();
    drop(cells);

    let k = opts.history;
    let lengths: Vec<u64> = groups.iter().map(|g| g.len() as u64).collect();
    // Every joint space first: an impossible one is refused before anything is counted.
    let too_large = |too_large: sampling::TooLarge| AnalysisError::Measure {
        file: file.into(),
        columns: too_large.0,
        error: info::InfoError::StateSpaceTooLarge,
    };
    let plans = plan_spaces(&symbols, opts.max_block, k, &lengths).map_err(too_large)?;
    let predictive_plans = match opts.predictive {
        Some((past, future)) => symbols
            .iter()
            .map(|c| extended::predictive_sampling(c, past, future, &lengths).map(Some))
            .collect::<Result<Vec<_>, _>>()
            .map_err(too_large)?,
        None => vec![None; symbols.len()],
    };
    let is_condition = |a: usize| condition_index.contains(&chosen[a]);
    let conditional_plans = plans
        .pairs
        .iter()
        .map(|(_, (a, b), _)| {
            if conditions.is_empty() || is_condition(*a) || is_condition(*b) {
                return Ok(None);
            }
            let (ca, cb) = (&symbols[*a], &symbols[*b]);
            extended::conditional_te_sampling(ca, cb, &conditions, k, &lengths).map(Some)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(too_large)?;
    let integration_plan = if opts.integration {
        Some(extended::integration_sampling(&symbols, &lengths).map_err(too_large)?)
    } else {
        None
    };

    let estimators = if opts.estimators.is_empty() {
        Estimator::ALL.to_vec()
    } else {
        opts.estimators.clone()
    };
    let mut columns = BTreeMap::new();
    for (((name, labels, runs), plan), predictive) in
        symbols.iter().zip(&plans.columns).zip(&predictive_plans)
    {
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
        let mut undersampled = plan.undersampled();
        let predictive_information = match (opts.predictive, predictive) {
            (Some((past, future)), Some(s)) => {
                if s.is_undersampled() {
                    undersampled.insert("predictive_information", Undersampled::One(*s));
                }
                Some(extended::predictive(&x, past, future).map_err(m)?)
            }
            _ => None,
        };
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
                predictive_information,
                undersampled,
            },
        );
    }
    let mut pairs = BTreeMap::new();
    for ((key, (a, b), plan), conditional) in plans.pairs.iter().zip(&conditional_plans) {
        let ((_, _, ra), (_, _, rb)) = (&symbols[*a], &symbols[*b]);
        let (xa, xb) = (ensemble(ra), ensemble(rb));
        let m = |error| AnalysisError::Measure {
            file: file.into(),
            columns: format!("columns `{}` -> `{}`", symbols[*a].0, symbols[*b].0),
            error,
        };
        let (relative_entropy, cross_entropy) = if opts.divergence {
            let (d, h) = extended::divergence(&symbols[*a], &symbols[*b]).map_err(m)?;
            (Some(d), Some(h))
        } else {
            (None, None)
        };
        let mut undersampled: BTreeMap<&'static str, Sampling> = plan
            .iter()
            .filter(|(_, s)| s.is_undersampled())
            .map(|&(key, s)| (key, s))
            .collect();
        let conditional_transfer_entropy = match conditional {
            Some(s) => {
                if s.is_undersampled() {
                    undersampled.insert("conditional_transfer_entropy", *s);
                }
                let (ca, cb) = (&symbols[*a], &symbols[*b]);
                Some(extended::conditional_te(ca, cb, &conditions, k).map_err(m)?)
            }
            None => None,
        };
        pairs.insert(
            key.clone(),
            PairReport {
                mutual_information: info::mutual_information(&xa, &xb).map_err(m)?,
                conditional_entropy: info::conditional_entropy(&xb, &xa).map_err(m)?,
                transfer_entropy: info::transfer_entropy(&xa, &xb, k).map_err(m)?,
                relative_entropy,
                cross_entropy,
                conditional_transfer_entropy,
                undersampled,
            },
        );
    }
    let integration =
        match integration_plan {
            Some(s) => Some(extended::integration(&symbols, s).map_err(|error| {
                AnalysisError::Measure {
                    file: file.into(),
                    columns: format!("columns {}", extended::names(&symbols)),
                    error,
                }
            })?),
            None => None,
        };
    Ok(Analysis {
        rows,
        runs: groups.len(),
        history: k,
        columns,
        pairs,
        skipped,
        conditions: conditions.iter().map(|c| c.0.clone()).collect(),
        integration,
        order: symbols.iter().map(|(n, _, _)| n.clone()).collect(),
    })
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

    /// `t, x, state, label` rows like a learning.csv: a counter, a measurement and labels.
    fn trajectory(rows: usize) -> String {
        let mut text = String::from("t,x,state,label\n");
        for i in 0..rows {
            let label = ["F", "L", "R"][i % 3];
            text.push_str(&format!("{i},{:.3},{},{label}\n", i as f64 * 0.37, i % 4));
        }
        text
    }

    #[test]
    fn counters_and_measurements_are_continuous_in_small_files() {
        let a = run(&trajectory(100), &AnalysisOptions::default()).unwrap();
        assert_eq!(a.skipped, vec!["t".to_string(), "x".to_string()]);
        assert_eq!(a.order, vec!["state".to_string(), "label".to_string()]);
        // Within runs: `t` restarts in each run and is still a counter.
        let mut text = String::from("run,t,s\n");
        for r in 0..4 {
            for t in 0..30 {
                text.push_str(&format!("{r},{t},{}\n", t % 3));
            }
        }
        let opts = AnalysisOptions {
            run_column: Some("run".into()),
            ..AnalysisOptions::default()
        };
        let a = run(&text, &opts).unwrap();
        assert_eq!(a.skipped, vec!["t".to_string()]);
        // Asked for by name, a counter is refused with the reason; discrete levels are not.
        let opts = AnalysisOptions {
            columns: vec!["t".into()],
            ..AnalysisOptions::default()
        };
        let e = run(&trajectory(100), &opts).unwrap_err().to_string();
        assert!(e.contains("100 distinct numbers in 100 rows"), "{e}");
        let levels = "r,s\n0.5,a\n1.5,b\n0.5,a\n2.5,b\n";
        assert_eq!(
            run(levels, &AnalysisOptions::default()).unwrap().skipped,
            ["r"]
        );
        let opts = AnalysisOptions {
            columns: vec!["r".into()],
            ..AnalysisOptions::default()
        };
        assert_eq!(run(levels, &opts).unwrap().columns["r"].alphabet, 3);
        // A tiny file of integers is labels.
        let short = AnalysisOptions {
            max_block: 2,
            ..AnalysisOptions::default()
        };
        let a = run("a\n1\n2\n3\n", &short).unwrap();
        assert!(a.skipped.is_empty() && a.columns.contains_key("a"));
    }

    #[test]
    fn duplicate_column_names_are_refused() {
        let e = run("a,b,a\n1,2,3\n", &AnalysisOptions::default())
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "t.csv: the header names column `a` twice (fields 1 and 3)"
        );
    }

    #[test]
    fn measures_with_few_observations_per_state_are_marked() {
        // 30 rows of a binary column: H(1) has 2 states for 30 observations (enough), H(2) 4
        // for 29 windows, the pair 4 for 30 and TE(a->b) 8 for 29 (too few).
        let mut text = String::from("a,b\n");
        for i in 0..30 {
            text.push_str(&format!(
                "{},{}\n",
                ["p", "q"][(i * 7 / 3) % 2],
                ["u", "v"][i % 2]
            ));
        }
        let opts = AnalysisOptions {
            max_block: 3,
            ..AnalysisOptions::default()
        };
        let a = run(&text, &opts).unwrap();
        let c = &a.columns["a"];
        let s = |joint_states, observations| Sampling {
            joint_states,
            observations,
        };
        assert!(!c.undersampled.contains_key("entropy"));
        assert_eq!(
            c.undersampled["block_entropy"],
            Undersampled::Blocks(vec![None, Some(s(4, 29)), Some(s(8, 28))])
        );
        assert_eq!(c.undersampled["entropy_rate"], Undersampled::One(s(4, 29)));
        let p = &a.pairs["a->b"];
        assert_eq!(p.undersampled["transfer_entropy"], s(8, 29));
        assert_eq!(p.undersampled["mutual_information"], s(4, 30));
        let text = a.text("t.csv");
        assert!(text.contains("* undersampled"), "{text}");
        assert!(text.contains("(4 joint states, 29 observations)"), "{text}");
        // Enough rows: nothing marked.
        let long: String = text_rows(2000);
        let a = run(&long, &AnalysisOptions::default()).unwrap();
        assert!(
            a.columns["a"].undersampled.is_empty(),
            "{:?}",
            a.columns["a"].undersampled
        );
        assert!(!a.text("t.csv").contains("undersampled"));
    }

    fn text_rows(n: usize) -> String {
        let mut text = String::from("a\n");
        for i in 0..n {
            text.push_str(["p\n", "q\n"][(i * i / 3) % 2]);
        }
        text
    }

    #[test]
    fn impossible_joint_spaces_are_refused_before_counting() {
        // 3000 labels: 3000^5 < 2^64 < 3000^6. The refusal names the first impossible
        // measure, which the toolkit would reach only after counting H(1) … H(5).
        let mut text = String::from("a\n");
        for i in 0..3000 {
            text.push_str(&format!("l{i}\n"));
        }
        let opts = AnalysisOptions {
            max_block: 32,
            ..AnalysisOptions::default()
        };
        let e = run(&text, &opts).unwrap_err().to_string();
        assert_eq!(
            e,
            "t.csv: column `a` (3000 labels): block entropy H(6): state space too large: more than 2^64 joint states"
        );
        let opts = AnalysisOptions {
            history: 3,
            ..AnalysisOptions::default()
        };
        let e = run(&text, &opts).unwrap_err().to_string();
        assert!(e.contains("excess entropy with history k = 3"), "{e}");
    }
}
