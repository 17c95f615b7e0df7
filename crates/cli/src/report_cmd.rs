//! `entrobot report` and `entrobot replay`: figures, `report.html` and `replay.html` made
//! from a results directory by `entrobot-report`, written into it as one staged set by the
//! lab's [`Transaction`] (all or nothing; other files of the directory are left alone).

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use entrobot_lab::results::Transaction;
use entrobot_report::{ReplaySource, Results};

#[derive(Args, Debug)]
pub struct ReportArgs {
    /// A results directory written by `entrobot reproduce`.
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
}

#[derive(Args, Debug)]
pub struct ReplayArgs {
    /// A results directory written by `entrobot reproduce`.
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
    /// Replay the first evaluation run of policy K (from trajectories.csv).
    #[arg(long, value_name = "K", conflicts_with = "learning")]
    pub policy: Option<u32>,
    /// Replay the learning trial (from learning.csv); the default.
    #[arg(long)]
    pub learning: bool,
    /// The HTML file to write [default: DIR/replay.html, or DIR/replay-policy-K.html].
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

fn check_dir(dir: &Path) -> Result<()> {
    if !dir.is_dir() {
        bail!("{}: not a results directory", dir.display());
    }
    Ok(())
}

/// Refuses an output `file` that is one of the files of the results directory `dir` replay
/// reads from (`learning.csv`, `manifest.json`, …) — anything existing in `dir` or below it
/// but a replay page (`replay*.html`), however the path spells it (`..`, symbolic links).
fn check_not_input(dir: &Path, file: &Path) -> Result<()> {
    let (Ok(dir_c), Ok(file_c)) = (std::fs::canonicalize(dir), std::fs::canonicalize(file)) else {
        // A file that does not exist yet is no input.
        return Ok(());
    };
    let name = file_c
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default();
    let replay_page = file_c.parent() == Some(dir_c.as_path())
        && name.starts_with("replay")
        && name.ends_with(".html");
    if file_c.starts_with(&dir_c) && !replay_page {
        bail!(
            "--out {}: is one of the inputs of replay (a file of the results directory {}); write the replay to a new file (such as {}/replay.html); nothing was written",
            file.display(),
            dir.display(),
            dir.display()
        );
    }
    Ok(())
}

/// Stages `files` (paths relative to `dir`) and renames them all into place, or none of them.
fn write_files(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<()> {
    let mut tx = Transaction::into_dir(dir)?;
    for (rel, bytes) in files {
        tx.bytes(rel, bytes)?;
    }
    tx.commit()?;
    Ok(())
}

/// Stages the report of the results staged in `tx` (read back from its staging directory)
/// into the same transaction.
pub fn stage_report(tx: &mut Transaction) -> Result<usize> {
    let rendered = entrobot_report::render(tx.path())?;
    for (rel, bytes) in &rendered.files {
        tx.bytes(rel, bytes)?;
    }
    Ok(rendered.files.len())
}

/// Writes `figures/*.svg`, `figures/*.png`, `report.html` and `replay.html` (the learning trial) into the
/// results directory `dir`, from its files alone.
pub fn write_report(dir: &Path) -> Result<usize> {
    check_dir(dir)?;
    if entrobot_report::checkpoints::is_checkpoints(dir) {
        let files = entrobot_report::checkpoints::render_checkpoints(dir)?;
        write_files(dir, &files)?;
        return Ok(files.len());
    }
    let rendered = entrobot_report::render(dir)?;
    write_files(dir, &rendered.files)?;
    Ok(rendered.files.len())
}

/// `entrobot report DIR`.
pub fn cmd_report(a: ReportArgs, out: &mut dyn Write) -> Result<()> {
    let n = write_report(&a.dir)?;
    let what = if entrobot_report::checkpoints::is_checkpoints(&a.dir) {
        "figures/checkpoints_*.svg and *.png, checkpoints.html"
    } else {
        "figures/*.svg and *.png, report.html, replay.html"
    };
    writeln!(out, "{n} files written to {}: {what}", a.dir.display())?;
    Ok(())
}

/// `entrobot replay DIR [--policy K | --learning] [--out FILE]`.
pub fn cmd_replay(a: ReplayArgs, out: &mut dyn Write) -> Result<()> {
    check_dir(&a.dir)?;
    let source = match a.policy {
        Some(k) => ReplaySource::Policy(k),
        None => ReplaySource::Learning,
    };
    let file = a.out.clone().unwrap_or_else(|| match source {
        ReplaySource::Learning => a.dir.join("replay.html"),
        ReplaySource::Policy(k) => a.dir.join(format!("replay-policy-{k}.html")),
    });
    if file.is_dir() {
        bail!("--out {}: is a directory", file.display());
    }
    check_not_input(&a.dir, &file)?;
    let results = Results::read(&a.dir)?;
    let html = entrobot_report::replay::replay_html(&results, source)?;
    let parent = match file.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = file
        .file_name()
        .with_context(|| format!("--out {}: no file name", file.display()))?;
    write_files(&parent, &[(PathBuf::from(name), html.into_bytes())])?;
    writeln!(out, "Replay written to {}", file.display())?;
    Ok(())
}
