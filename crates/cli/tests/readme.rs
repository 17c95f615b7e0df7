//! The README's examples work (issue 14, item 9), read from the README itself so the test
//! follows it as it changes:
//!
//! - every `entrobot …` and `cargo run … -- …` line of its shell code blocks, and every
//!   command given after "Example:" in its prose, runs and exits 0 against this build (a
//!   `cargo run` line runs this build's binary with the arguments after `--`), one after the
//!   other in one scratch directory that holds a copy of `examples/`, as a reader would type
//!   them; a line whose comment says `# needs: …` (a cluster, an optional library, a file of
//!   one's own) is not run but named as skipped;
//! - every file listed in a `| file | … |` table is written by the command of its section
//!   (`sweep` under a "Sweeps" heading, `study` under "Many trials", else `reproduce`), and every
//!   column named in backticks beside a CSV file is in its header (`<measure>_first` matches
//!   any column of that form; a name that is one of the file's values, such as `final`, is
//!   accepted as a value), every key named beside a JSON file is in it;
//! - the sweep plan shown under "Sweeps" is `examples/noise.toml`, word for word.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn readme() -> String {
    std::fs::read_to_string(repo().join("README.md")).expect("README.md")
}

/// One command line of the README with where it was found.
struct Example {
    line: usize,
    text: String,
    args: Vec<String>,
    needs: Option<String>,
}

/// Splits a shell line into words: whitespace separates, '…' and "…" quote.
fn words(s: &str) -> Vec<String> {
    let (mut out, mut cur, mut quote, mut any) = (Vec::new(), String::new(), None, false);
    for c in s.chars() {
        match (quote, c) {
            (None, '\'' | '"') => {
                quote = Some(c);
                any = true;
            }
            (Some(q), c) if c == q => quote = None,
            (None, c) if c.is_whitespace() => {
                if any {
                    out.push(std::mem::take(&mut cur));
                    any = false;
                }
            }
            (_, c) => {
                cur.push(c);
                any = true;
            }
        }
    }
    if any {
        out.push(cur);
    }
    out
}

/// The arguments an example line passes to `entrobot`, or `None` when it is another command.
fn entrobot_args(command: &str) -> Option<Vec<String>> {
    let w = words(command);
    match w.first().map(String::as_str) {
        Some("entrobot") => Some(w[1..].to_vec()),
        Some("cargo") if w.get(1).map(String::as_str) == Some("run") => Some(
            w.iter()
                .position(|a| a == "--")
                .map(|i| w[i + 1..].to_vec())
                .unwrap_or_default(),
        ),
        _ => None,
    }
}

fn parse_line(line: usize, text: &str) -> Option<Example> {
    // A comment starts at " #" (no example argument holds one).
    let (command, comment) = match text.find(" #") {
        Some(i) => (&text[..i], text[i + 2..].trim()),
        None => (text, ""),
    };
    let args = entrobot_args(command.trim())?;
    let needs = comment.strip_prefix("needs:").map(|r| r.trim().to_string());
    Some(Example {
        line,
        text: command.trim().to_string(),
        args,
        needs,
    })
}

/// Every example line: shell code blocks (continuation lines joined) and "Example: `…`".
fn examples(readme: &str) -> Vec<Example> {
    let mut out = Vec::new();
    let mut block: Option<bool> = None; // Some(is a shell block) inside a fence
    let mut pending: Option<(usize, String)> = None;
    for (i, line) in readme.lines().enumerate() {
        let n = i + 1;
        if let Some(info) = line.trim_start().strip_prefix("```") {
            block = match block {
                Some(_) => None,
                None => Some(matches!(info.trim(), "sh" | "bash" | "shell" | "console")),
            };
            continue;
        }
        match block {
            Some(true) => {
                let (start, mut text) = pending.take().unwrap_or((n, String::new()));
                text.push_str(line.trim());
                if let Some(cont) = text.strip_suffix('\\') {
                    pending = Some((start, format!("{} ", cont.trim_end())));
                    continue;
                }
                let text = text.strip_prefix("$ ").unwrap_or(&text).to_string();
                out.extend(parse_line(start, &text));
            }
            Some(false) => {}
            None => {
                let mut rest = line;
                while let Some(i) = rest.find("Example: `") {
                    rest = &rest[i + "Example: `".len()..];
                    if let Some(end) = rest.find('`') {
                        out.extend(parse_line(n, &rest[..end]));
                        rest = &rest[end..];
                    }
                }
            }
        }
    }
    out
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

/// Tells `scripts/test.sh` (through `ENTROBOT_SKIP_LOG`) what was skipped and why: libtest
/// captures what a passing test prints, so a message alone would never be seen.
fn record_skip(what: &str) {
    eprintln!("SKIPPED {what}");
    if let Some(path) = std::env::var_os("ENTROBOT_SKIP_LOG") {
        use std::io::Write;
        if let Ok(mut f) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
        {
            let _ = writeln!(f, "{what}");
        }
    }
}

#[test]
fn readme_parser_finds_commands_continuations_and_needs() {
    let text = "\
```sh
entrobot study --trials 3 --out s        # a comment
cargo run --release -- reproduce --seed 2
cargo build
ENTROBOT=x bash run.sh \\
  --flag
entrobot sweep 'a b.toml' \\
  --out o
entrobot merge d --out o                  # needs: a Slurm cluster
```
```toml
entrobot = 1
```
Run it. Example: `entrobot evaluate --policy 0=F`.
";
    let ex = examples(text);
    let got: Vec<_> = ex.iter().map(|e| (e.line, e.args.join("|"))).collect();
    assert_eq!(
        got,
        [
            (2, "study|--trials|3|--out|s".to_string()),
            (3, "reproduce|--seed|2".to_string()),
            (7, "sweep|a b.toml|--out|o".to_string()),
            (9, "merge|d|--out|o".to_string()),
            (14, "evaluate|--policy|0=F".to_string()),
        ]
    );
    assert_eq!(ex[3].needs.as_deref(), Some("a Slurm cluster"));
    assert!(ex[0].needs.is_none());
    assert_eq!(entrobot_args("cargo run"), Some(vec![]));
}

#[test]
fn every_readme_example_runs() {
    let readme = readme();
    let ex = examples(&readme);
    assert!(
        ex.iter()
            .any(|e| e.args.first().map(String::as_str) == Some("reproduce")),
        "no `reproduce` example found: the README parser is broken"
    );
    let dir = tempfile::tempdir().unwrap();
    copy_dir(&repo().join("examples"), &dir.path().join("examples"));
    let mut failed = Vec::new();
    for e in &ex {
        if let Some(needs) = &e.needs {
            record_skip(&format!(
                "README example (line {}) `{}`: needs {needs}",
                e.line, e.text
            ));
            continue;
        }
        let out = Command::new(env!("CARGO_BIN_EXE_entrobot"))
            .args(&e.args)
            .current_dir(dir.path())
            .env_remove("SLURM_ARRAY_TASK_ID")
            .output()
            .unwrap();
        if !out.status.success() {
            failed.push(format!(
                "README line {}: `{}` exited with {}: {}",
                e.line,
                e.text,
                out.status,
                String::from_utf8_lossy(&out.stderr).trim()
            ));
        }
    }
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}

/// A `| file | … |` table row: the files in its first cell, the backticked names of the rest.
struct Row {
    line: usize,
    section: String,
    files: Vec<String>,
    names: Vec<String>,
}

fn ticked(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

fn file_rows(readme: &str) -> Vec<Row> {
    let (mut rows, mut section, mut in_table) = (Vec::new(), String::new(), false);
    for (i, line) in readme.lines().enumerate() {
        if line.starts_with('#') {
            section = line.trim_start_matches('#').trim().to_string();
        }
        let cells: Vec<&str> = line.trim().trim_matches('|').split('|').collect();
        if !line.trim_start().starts_with('|') {
            in_table = false;
            continue;
        }
        if cells[0].trim() == "file" {
            in_table = true;
            continue;
        }
        if !in_table || cells[0].trim().starts_with("---") {
            continue;
        }
        rows.push(Row {
            line: i + 1,
            section: section.clone(),
            files: ticked(cells[0]),
            names: cells[1..].iter().flat_map(|c| ticked(c)).collect(),
        });
    }
    rows
}

/// The column names a backticked span lists: `a, b, …` or one name (`<x>` a wildcard);
/// anything else (`runs = 1`, `t = 0, 10, …`, `1`, `learning.moves`) names no column.
fn column_names(span: &str) -> Vec<String> {
    let items: Vec<&str> = span
        .split(',')
        .map(str::trim)
        .filter(|s| *s != "…")
        .collect();
    let is_name = |s: &&str| {
        let mut c = s.chars();
        c.next()
            .is_some_and(|f| f.is_ascii_alphabetic() || f == '_' || f == '<')
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || "_<>".contains(c))
    };
    if !items.is_empty() && items.iter().all(is_name) {
        items.into_iter().map(str::to_string).collect()
    } else {
        Vec::new()
    }
}

fn matches(pattern: &str, column: &str) -> bool {
    match pattern.split_once('<') {
        Some((pre, rest)) => {
            let post = rest.split_once('>').map_or("", |(_, p)| p);
            column.len() > pre.len() + post.len()
                && column.starts_with(pre)
                && column.ends_with(post)
        }
        None => pattern == column,
    }
}

fn json_keys(v: &serde_json::Value, keys: &mut BTreeSet<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, v) in m {
                keys.insert(k.clone());
                json_keys(v, keys);
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|v| json_keys(v, keys)),
        _ => {}
    }
}

fn run(dir: &Path, args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_entrobot"))
        .args(args)
        .current_dir(dir)
        .env_remove("SLURM_ARRAY_TASK_ID")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "entrobot {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Checks one listed file in `dir`; returns the problems found.
fn check_file(dir: &Path, row: &Row, file: &str) -> Vec<String> {
    let path = dir.join(file);
    let at = format!("README line {} (`{file}`)", row.line);
    if !path.is_file() {
        return vec![format!("{at}: not written to {}", path.display())];
    }
    // Only the CSV and JSON files are read as text (a PNG is not UTF-8).
    let text = if file.ends_with(".csv") || file.ends_with(".json") {
        std::fs::read_to_string(&path).expect("a text file")
    } else {
        String::new()
    };
    let mut problems = Vec::new();
    if file.ends_with(".csv") {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let values: BTreeSet<&str> = lines.flat_map(|l| l.split(',')).collect();
        for name in row.names.iter().flat_map(|s| column_names(s)) {
            if !header.iter().any(|c| matches(&name, c)) && !values.contains(name.as_str()) {
                problems.push(format!(
                    "{at}: no column `{name}` (header: {})",
                    header.join(",")
                ));
            }
        }
    } else if file.ends_with(".json") {
        let v: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
        let mut keys = BTreeSet::new();
        json_keys(&v, &mut keys);
        for name in row.names.iter().flat_map(|s| column_names(s)) {
            if !keys.contains(&name) && !["null", "true", "false"].contains(&name.as_str()) {
                problems.push(format!("{at}: no key `{name}`"));
            }
        }
    }
    problems
}

#[test]
fn every_file_in_the_readme_tables_is_written_with_its_columns() {
    let readme = readme();
    let rows = file_rows(&readme);
    assert!(
        rows.iter()
            .any(|r| r.files.iter().any(|f| f == "summary.csv")),
        "no file table found: the README parser is broken"
    );
    let tmp = tempfile::tempdir().unwrap();
    let (r, s, w) = (
        tmp.path().join("r"),
        tmp.path().join("s"),
        tmp.path().join("w"),
    );
    let plan = tmp.path().join("plan.toml");
    std::fs::write(
        &plan,
        "trials = 4\n[config]\nevaluation.runs = 2\n[grid]\n\"world.turn_noise_max\" = [0.0, 0.06]\n",
    )
    .unwrap();
    let d = tmp.path();
    run(
        d,
        &["reproduce", "--runs", "3", "--out", r.to_str().unwrap()],
    );
    let study = [
        "study",
        "--trials",
        "6",
        "--runs",
        "2",
        "--threads",
        "1",
        "--out",
    ];
    run(d, &[&study[..], &[s.to_str().unwrap()]].concat());
    let plan = plan.to_str().unwrap();
    run(
        d,
        &[
            "sweep",
            plan,
            "--threads",
            "1",
            "--out",
            w.to_str().unwrap(),
        ],
    );
    let mut problems = Vec::new();
    for row in &rows {
        let section = row.section.to_lowercase();
        let dir = if section.starts_with("sweep") {
            &w
        } else if section.contains("many trials") || section.contains("study") {
            &s
        } else {
            &r
        };
        for file in &row.files {
            problems.extend(check_file(dir, row, file));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_readme_sweep_plan_is_examples_noise_toml() {
    let readme = readme();
    let at = readme
        .find("A plan is TOML")
        .expect("the README shows examples/noise.toml under Sweeps");
    let rest = &readme[at..];
    let start = rest.find("```toml\n").expect("a toml block after it") + "```toml\n".len();
    let shown = &rest[start..start + rest[start..].find("```").unwrap()];
    let file = std::fs::read_to_string(repo().join("examples/noise.toml")).unwrap();
    // The file opens with a comment on how to run it; the plan is everything after.
    let plan: String = file
        .lines()
        .skip_while(|l| l.starts_with('#') || l.is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(
        shown, plan,
        "README's sweep plan differs from examples/noise.toml"
    );
}
