//! Figures of a checkpoints result (`entrobot.protocol`, `entrobot.sb3`; manifest kind
//! `"checkpoints"`): the entropies of states, actions and binned rewards, and total reward,
//! against training steps, each as its mean over the frozen runs with its 95% band — read
//! from the directory's `summary.csv` (nothing is recomputed), with a short
//! `checkpoints.html` holding both and the findings of `findings.json`.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::chart::{Axis, Entry, LineChart, Marker, PALETTE, Series, SeriesKind, inline_svg};
use crate::figures::png_name;
use crate::html::esc;
use crate::png::svg_to_png;

/// A checkpoints directory that cannot be drawn: the file and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct CheckpointsReportError(pub String);

type Res<T> = Result<T, CheckpointsReportError>;

/// `(step, mean, low, high)` at every checkpoint.
type Curve = Vec<(f64, f64, f64, f64)>;

fn read(path: &Path) -> Res<Vec<u8>> {
    std::fs::read(path)
        .map_err(|e| CheckpointsReportError(format!("cannot read {}: {e}", path.display())))
}

/// Whether `dir` holds a checkpoints result (its manifest says so).
pub fn is_checkpoints(dir: &Path) -> bool {
    std::fs::read(dir.join("manifest.json"))
        .ok()
        .and_then(|b| serde_json::from_slice::<serde_json::Value>(&b).ok())
        .is_some_and(|m| m.get("kind").and_then(|k| k.as_str()) == Some("checkpoints"))
}

fn summary(dir: &Path) -> Res<Vec<BTreeMap<String, String>>> {
    let path = dir.join("summary.csv");
    let bytes = read(&path)?;
    let bad = |e: csv::Error| CheckpointsReportError(format!("{}: {e}", path.display()));
    let mut r = csv::Reader::from_reader(bytes.as_slice());
    let header: Vec<String> = r.headers().map_err(bad)?.iter().map(String::from).collect();
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(bad)?;
        rows.push(
            header
                .iter()
                .cloned()
                .zip(rec.iter().map(String::from))
                .collect(),
        );
    }
    if rows.is_empty() {
        return Err(CheckpointsReportError(format!(
            "{}: no checkpoints",
            path.display()
        )));
    }
    Ok(rows)
}

/// `(step, mean, low, high)` of `key` at every checkpoint; empty when it was not measured.
fn curve(rows: &[BTreeMap<String, String>], key: &str) -> Res<Curve> {
    let mut out = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        let cell = |c: &str| r.get(c).map(String::as_str).unwrap_or("");
        let mean = cell(&format!("{key}_mean"));
        if mean.is_empty() {
            return Ok(Vec::new());
        }
        let num = |c: &str, s: &str| {
            s.parse::<f64>().map_err(|_| {
                CheckpointsReportError(format!(
                    "summary.csv: row {}, {c} = {s:?} is not a number",
                    i + 2
                ))
            })
        };
        let step = num("step", cell("step"))?;
        let m = num("mean", mean)?;
        let ci = match cell(&format!("{key}_ci95")) {
            "" => 0.0,
            s => num("ci95", s)?,
        };
        out.push((step, m, m - ci, m + ci));
    }
    Ok(out)
}

fn chart(title: &str, y_desc: &str, curves: &[(String, Curve)]) -> String {
    let pts = curves.iter().flat_map(|c| c.1.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, _, lo, hi) in pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(lo), y1.max(hi));
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    if y1 <= y0 {
        (y0, y1) = (y0 - 0.5, y1 + 0.5);
    }
    let markers = [
        Marker::Circle,
        Marker::Triangle,
        Marker::Square,
        Marker::Circle,
    ];
    let series: Vec<Series> = curves
        .iter()
        .enumerate()
        .map(|(i, (name, c))| Series {
            name: name.clone(),
            kind: SeriesKind::BandLine,
            color: PALETTE[i % PALETTE.len()],
            marker: markers[i % markers.len()],
            points: c.iter().map(|p| (p.0, p.1)).collect(),
            band: c.iter().map(|p| (p.0, p.2, p.3)).collect(),
        })
        .collect();
    let legend: Vec<Entry> = series
        .iter()
        .map(|s| Entry::new(s.name.clone(), s.kind, s.color, s.marker))
        .collect();
    LineChart {
        title,
        x_desc: "training step of the checkpoint",
        y_desc,
        x: Axis::nice(x0.min(0.0), x1, true, 8),
        y: Axis::nice(y0.min(0.0), y1, false, 6),
        x_grid: true,
        series: &series,
        legend: &legend,
    }
    .svg()
}

/// Renders `figures/checkpoints_entropy.{svg,png}`, `figures/checkpoints_reward.{svg,png}`
/// and `checkpoints.html` from the checkpoints directory `dir`: paths relative to it, bytes.
pub fn render_checkpoints(dir: &Path) -> Res<Vec<(PathBuf, Vec<u8>)>> {
    if !is_checkpoints(dir) {
        return Err(CheckpointsReportError(format!(
            "{}: not a checkpoints result (its manifest.json has no \"kind\": \"checkpoints\")",
            dir.join("manifest.json").display()
        )));
    }
    let rows = summary(dir)?;
    let mut entropy = Vec::new();
    for (key, label) in [
        ("H_state", "H(S)"),
        ("H_action", "H(A)"),
        ("H_R0", "H(R0)"),
        ("H_R2", "H(R2)"),
    ] {
        let c = curve(&rows, key)?;
        if !c.is_empty() {
            entropy.push((label.to_string(), c));
        }
    }
    let reward = vec![("total reward".to_string(), curve(&rows, "total_reward")?)];
    let figures = [
        (
            "checkpoints_entropy.svg",
            chart(
                "Entropy of behaviour against training",
                "entropy (bits), mean over runs, 95% band",
                &entropy,
            ),
            "Entropies of the frozen checkpoints' runs against the training step.",
        ),
        (
            "checkpoints_reward.svg",
            chart(
                "Total reward against training",
                "total reward per run, mean, 95% band",
                &reward,
            ),
            "Total reward of the frozen checkpoints' runs against the training step.",
        ),
    ];
    let findings: serde_json::Value = serde_json::from_slice(&read(&dir.join("findings.json"))?)
        .map_err(|e| {
            CheckpointsReportError(format!("{}: {e}", dir.join("findings.json").display()))
        })?;
    let mut html = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>entrobot checkpoints</title></head><body>\n<h1>Entropy of behaviour at training checkpoints</h1>\n",
    );
    let mut files = Vec::new();
    for (file, svg, caption) in figures {
        let png = svg_to_png(&svg)
            .map_err(|e| CheckpointsReportError(format!("cannot draw {file}: {e}")))?;
        let _ = writeln!(
            html,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            inline_svg(&svg),
            esc(caption)
        );
        files.push((PathBuf::from("figures").join(png_name(file)), png));
        files.push((PathBuf::from("figures").join(file), svg.into_bytes()));
    }
    html.push_str("<h2>Findings</h2>\n<ul>\n");
    for f in findings["findings"].as_array().into_iter().flatten() {
        let holds = match f["holds"].as_bool() {
            Some(true) => "holds",
            Some(false) => "does not hold",
            None => "does not apply",
        };
        let _ = writeln!(
            html,
            "<li><b>{}</b> {}: {} <br><small>{}</small></li>",
            esc(f["id"].as_str().unwrap_or("")),
            holds,
            esc(f["claim"].as_str().unwrap_or("")),
            esc(f["evidence"].as_str().unwrap_or(""))
        );
    }
    html.push_str("</ul>\n<p>Numbers in <code>summary.csv</code>, <code>runs.csv</code>, <code>effects.csv</code>.</p>\n</body></html>\n");
    files.push((PathBuf::from("checkpoints.html"), html.into_bytes()));
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path) {
        std::fs::write(
            dir.join("manifest.json"),
            r#"{"kind": "checkpoints", "seed": 1}"#,
        )
        .unwrap();
        std::fs::write(
            dir.join("summary.csv"),
            "checkpoint,step,runs,total_reward_first,total_reward_mean,total_reward_ci95,H_state_first,H_state_mean,H_state_ci95,H_R1_first,H_R1_mean,H_R1_ci95\n\
             1,0,2,1,1,0.5,2,2,0.1,,,\n2,500,2,3,3,,1,1,,,,\n",
        )
        .unwrap();
        std::fs::write(
            dir.join("findings.json"),
            r#"{"findings": [{"id": "C1", "claim": "a <claim>", "holds": true, "evidence": "e"}]}"#,
        )
        .unwrap();
    }

    #[test]
    fn figures_plot_the_summary() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path());
        let files = render_checkpoints(dir.path()).unwrap();
        let names: Vec<String> = files.iter().map(|f| f.0.display().to_string()).collect();
        assert_eq!(
            names,
            [
                "figures/checkpoints_entropy.png",
                "figures/checkpoints_entropy.svg",
                "figures/checkpoints_reward.png",
                "figures/checkpoints_reward.svg",
                "checkpoints.html"
            ]
        );
        let svg = String::from_utf8(files[1].1.clone()).unwrap();
        assert!(svg.contains("H(S)") && !svg.contains("H(R1)"), "{svg}");
        let html = String::from_utf8(files[4].1.clone()).unwrap();
        assert!(html.contains("a &lt;claim&gt;"));
        let rows = summary(dir.path()).unwrap();
        assert_eq!(
            curve(&rows, "total_reward").unwrap(),
            [(0.0, 1.0, 0.5, 1.5), (500.0, 3.0, 3.0, 3.0)]
        );
        assert!(curve(&rows, "H_R1").unwrap().is_empty());
    }

    #[test]
    fn other_directories_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path());
        std::fs::write(dir.path().join("manifest.json"), r#"{"seed": 1}"#).unwrap();
        let e = render_checkpoints(dir.path()).unwrap_err();
        assert!(e.0.contains("not a checkpoints result"), "{e}");
        write(dir.path());
        std::fs::write(
            dir.path().join("summary.csv"),
            "checkpoint,step,H_state_mean\n1,x,2\n",
        )
        .unwrap();
        let e = render_checkpoints(dir.path()).unwrap_err();
        assert!(e.0.contains("row 2, step"), "{e}");
    }
}
