//! The figures, report and replay rendered from real results directories written by the lab
//! with a fixed seed: every file present, every SVG well-formed XML, the right series and
//! points; a single-run directory draws no bands; malformed directories are refused with
//! their file and line.

use std::path::{Path, PathBuf};

use entrobot_lab::config::ExperimentConfig;
use entrobot_lab::experiment::reproduce;
use entrobot_lab::results::Invocation;
use entrobot_lab::results::reproduce::write_reproduction;
use entrobot_report::{Figure, Results, SeriesKind, render};

fn results_dir(runs: u64) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let mut config = ExperimentConfig {
        seed: 1,
        ..Default::default()
    };
    config.evaluation.runs = runs;
    let rep = reproduce(&config, 0);
    let inv = Invocation {
        command_line: vec!["test".into()],
        wall_time_s: 0.0,
    };
    write_reproduction(dir.path(), &rep, inv).unwrap();
    dir
}

/// Keeps a copy of the rendered files under target/ for a person to look at.
fn keep(name: &str, files: &[(PathBuf, Vec<u8>)]) {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("report-test")
        .join(name);
    for (p, b) in files {
        let p = out.join(p);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, b).unwrap();
    }
}

fn attr<'a>(n: &roxmltree::Node<'a, 'a>, a: &str) -> &'a str {
    n.attribute(a).unwrap_or("")
}

/// Solid polylines (no dashes) of `color` whose point count is `points`.
fn polylines(doc: &roxmltree::Document, color: &str, points: usize) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && attr(n, "stroke") == color)
        .filter(|n| n.attribute("stroke-dasharray").is_none())
        .filter(|n| attr(n, "points").split_whitespace().count() == points)
        .count()
}

fn texts(doc: &roxmltree::Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

/// Markers of `color`: circles and polygons, hollow (`fill="none"`, stroked) or filled.
fn markers<'a>(
    doc: &'a roxmltree::Document<'a>,
    color: &str,
    hollow: bool,
) -> Vec<roxmltree::Node<'a, 'a>> {
    doc.descendants()
        .filter(|n| n.has_tag_name("circle") || n.has_tag_name("polygon"))
        .filter(|n| {
            if hollow {
                attr(n, "fill") == "none" && attr(n, "stroke") == color
            } else {
                attr(n, "fill") == color && n.attribute("fill-opacity").is_none()
            }
        })
        .collect()
}

/// The numeric tick labels of a chart.
fn tick_labels(doc: &roxmltree::Document) -> Vec<String> {
    texts(doc)
        .into_iter()
        .filter(|t| t.parse::<f64>().is_ok())
        .collect()
}

fn check_chart(f: &Figure, k: usize, legend: &[&str]) {
    let doc = roxmltree::Document::parse(&f.svg)
        .unwrap_or_else(|e| panic!("{} is not well-formed XML: {e}", f.file));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let texts = texts(&doc);
    assert!(
        texts.iter().any(|t| t == "policy number"),
        "{}: no x axis label",
        f.file
    );
    assert!(
        texts
            .iter()
            .any(|t| t.contains("(bits)") || t.contains("(points)")),
        "{}: no y unit",
        f.file
    );
    for name in legend {
        assert!(
            texts.iter().any(|t| t == name),
            "{}: the legend does not name {name}: {texts:?}",
            f.file
        );
    }
    // The x axis counts policies: 1, 2, …, k, integers.
    for i in 1..=k {
        assert!(texts.contains(&i.to_string()), "{}: no tick {i}", f.file);
    }
    // A light major grid only: one horizontal gridline per y tick (no minor lines).
    let grid = doc
        .descendants()
        .filter(|n| n.has_tag_name("line") && attr(n, "stroke") == "#E4E4E4")
        .count();
    let labels = tick_labels(&doc);
    assert!(
        grid >= 3 && grid <= labels.len() - k,
        "{}: {grid} gridlines for {} y ticks",
        f.file,
        labels.len() - k
    );
    // The legend is inside the plot, not in a column beside it: its box is narrower than a
    // third of the chart.
    let legend_box = doc
        .descendants()
        .find(|n| n.has_tag_name("rect") && attr(n, "stroke") == "#BBBBBB")
        .unwrap_or_else(|| panic!("{}: no legend box", f.file));
    let w: f64 = attr(&legend_box, "width").parse().unwrap();
    assert!(w < 760.0 / 3.0, "{}: legend {w} px wide", f.file);
    for s in &f.series {
        assert_eq!(
            s.points, k,
            "{}: {} has {} points",
            f.file, s.name, s.points
        );
        match s.kind {
            // One line of k points with a filled marker at each (the legend's are single).
            SeriesKind::Solid => {
                assert_eq!(
                    polylines(&doc, &s.color, k),
                    1,
                    "{}: {} line",
                    f.file,
                    s.name
                );
                let m = markers(&doc, &s.color, false);
                assert!(
                    m.len() >= k,
                    "{}: {} has {} markers",
                    f.file,
                    s.name,
                    m.len()
                );
            }
            // k hollow markers: true circles and triangles at sub-pixel positions.
            SeriesKind::Markers => {
                let m = markers(&doc, &s.color, true);
                assert!(
                    m.len() >= k,
                    "{}: {} has {} markers",
                    f.file,
                    s.name,
                    m.len()
                );
                for n in &m {
                    if n.has_tag_name("polygon") {
                        let c = attr(n, "points").split_whitespace().count();
                        assert!(c == 3 || c == 4, "{}: a marker of {c} points", f.file);
                    }
                }
            }
            SeriesKind::Band => {
                let n = doc
                    .descendants()
                    .filter(|n| {
                        n.has_tag_name("polygon")
                            && attr(n, "fill") == s.color
                            && attr(n, "points").split_whitespace().count() == 2 * k
                    })
                    .count();
                assert_eq!(n, 1, "{}: {} band", f.file, s.name);
            }
            SeriesKind::Dashed => {
                let n = doc
                    .descendants()
                    .filter(|n| {
                        n.has_tag_name("polyline")
                            && attr(n, "stroke") == s.color
                            && n.attribute("stroke-dasharray").is_some()
                            && attr(n, "points").split_whitespace().count() == k
                    })
                    .count();
                assert_eq!(n, 1, "{}: {} dashed line", f.file, s.name);
            }
            other => panic!("{}: a policy chart with a {other:?} series", f.file),
        }
    }
}

/// The PNG beside an SVG: twice its pixel size, and with text drawn (the same SVG without
/// its text elements renders differently in many pixels, so the shipped font was used).
fn check_png(f: &Figure) {
    let png = &f.png;
    assert_eq!(&png[1..4], b"PNG", "{}", f.file);
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
    let (w, h) = (be(16), be(20));
    let doc = roxmltree::Document::parse(&f.svg).unwrap();
    let sw: f64 = attr(&doc.root_element(), "width").parse().unwrap();
    let sh: f64 = attr(&doc.root_element(), "height").parse().unwrap();
    assert_eq!((w, h), ((2.0 * sw) as u32, (2.0 * sh) as u32), "{}", f.file);
    let without: String = f
        .svg
        .lines()
        .filter(|l| !l.starts_with("<text"))
        .collect::<Vec<_>>()
        .join("\n");
    let bare = entrobot_report::png::svg_to_png(&without).unwrap();
    let a = resvg::tiny_skia::Pixmap::decode_png(png).unwrap();
    let b = resvg::tiny_skia::Pixmap::decode_png(&bare).unwrap();
    let differ = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(p, q)| p != q)
        .count();
    assert!(differ > 2_000, "{}: only {differ} pixels of text", f.file);
}

#[test]
fn every_figure_report_and_replay_from_a_real_directory() {
    let dir = results_dir(20);
    let r = Results::read(dir.path()).unwrap();
    let k = r.policies.len();
    assert_eq!(
        k, 9,
        "seed 1 has 9 policies (pinned by the sim's golden tests)"
    );
    let out = render(dir.path()).unwrap();
    keep("runs20", &out.files);
    let names: Vec<String> = out
        .files
        .iter()
        .map(|(p, _)| p.display().to_string())
        .collect();
    for want in [
        "figures/arena.svg",
        "figures/states.svg",
        "figures/entropy.svg",
        "figures/reward-entropy.svg",
        "figures/total-reward.svg",
        "figures/predicted.svg",
        "figures/arena.png",
        "figures/states.png",
        "figures/entropy.png",
        "figures/reward-entropy.png",
        "figures/total-reward.png",
        "figures/predicted.png",
        "report.html",
        "replay.html",
    ] {
        assert!(
            names.iter().any(|n| n == want),
            "{want} not rendered: {names:?}"
        );
    }
    for (p, bytes) in &out.files {
        if p.extension().is_some_and(|e| e == "svg") {
            roxmltree::Document::parse(std::str::from_utf8(bytes).unwrap())
                .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        }
    }
    let fig = |name: &str| out.figures.iter().find(|f| f.file == name).unwrap();

    // entropy: band, mean, first run for H(S) and H(A).
    let e = fig("entropy.svg");
    assert_eq!(e.series.len(), 6);
    assert_eq!(
        e.series
            .iter()
            .filter(|s| s.kind == SeriesKind::Band)
            .count(),
        2
    );
    let styles = ["mean of 20 runs, 95% interval", "first run"];
    check_chart(
        e,
        k,
        &[&["H(S) state", "H(A) action"][..], &styles].concat(),
    );
    let re = fig("reward-entropy.svg");
    assert_eq!(re.series.len(), 9);
    check_chart(
        re,
        k,
        &[
            &["H(R0), 2 bins", "H(R1), 3 bins", "H(R2), 11 bins"][..],
            &styles,
        ]
        .concat(),
    );
    let tr = fig("total-reward.svg");
    assert_eq!(tr.series.len(), 3);
    check_chart(tr, k, &[&["total reward"][..], &styles].concat());
    // Total reward is a whole number of points: integer ticks, from 0.
    let doc = roxmltree::Document::parse(&tr.svg).unwrap();
    let labels = tick_labels(&doc);
    assert!(labels.iter().all(|t| !t.contains('.')), "{labels:?}");
    assert!(labels.iter().any(|t| t == "0"), "{labels:?}");
    let pr = fig("predicted.svg");
    assert_eq!(pr.series.len(), 4);
    assert_eq!(
        pr.series
            .iter()
            .filter(|s| s.kind == SeriesKind::Dashed)
            .count(),
        2
    );
    check_chart(
        pr,
        k,
        &["observed (mean of 20 runs)", "predicted (uniform states)"],
    );
    for f in &out.figures {
        check_png(f);
    }

    // arena: one path per policy with every move of its first run.
    let a = fig("arena.svg");
    assert_eq!(a.series.len(), k);
    let doc = roxmltree::Document::parse(&a.svg).unwrap();
    for (s, (_, moves)) in a.series.iter().zip(&r.trajectories) {
        assert_eq!(s.points, moves.len());
    }
    // Every run has the same length: one path of that many points per panel.
    let len = r.trajectories[0].1.len();
    assert_eq!(polylines(&doc, &a.series[0].color, len), k);
    // Start and end robot bodies (4-corner outlines), two per panel.
    let bodies = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("polygon")
                && attr(n, "fill") == "none"
                && attr(n, "points").split_whitespace().count() == 4
        })
        .count();
    assert_eq!(bodies, 2 * k + 2, "two per panel and two in the legend");
    // Four sensors per body, true circles at sub-pixel positions.
    let sensors: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle") && attr(n, "r") == "3")
        .collect();
    assert_eq!(sensors.len(), 8 * k);
    assert!(sensors.iter().any(|n| attr(n, "cx").contains('.')));
    // Integer cm ticks; every panel clear of the figure's edge.
    let labels = tick_labels(&doc);
    assert!(labels.iter().all(|t| !t.contains('.')), "{labels:?}");
    for n in doc.descendants().filter(|n| n.has_tag_name("rect")) {
        let x: f64 = attr(&n, "x").parse().unwrap();
        let y: f64 = attr(&n, "y").parse().unwrap();
        let w: f64 = attr(&n, "width").parse().unwrap();
        if w < 500.0 {
            assert!(
                x >= 10.0 && y >= 10.0,
                "a panel at {x}, {y} touches the edge"
            );
        }
    }
    // The arena's white area is to scale: width / height = 100 / 126.3.
    let white: Vec<(f64, f64)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("rect") && attr(n, "fill") == "#FFFFFF")
        .map(|n| {
            (
                attr(&n, "width").parse().unwrap(),
                attr(&n, "height").parse().unwrap(),
            )
        })
        .filter(|(w, _)| *w < 300.0)
        .collect();
    assert_eq!(white.len(), k, "{white:?}");
    for (w, h) in white {
        assert!((h / w - 1.263).abs() < 0.02, "{w} × {h}");
    }

    // states: 16 states, counts summing to the learning trial's moves.
    let st = fig("states.svg");
    assert_eq!(st.series.len(), 16);
    assert_eq!(
        st.series.iter().map(|s| s.points).sum::<usize>(),
        r.learning.moves as usize
    );
    let t = texts(&roxmltree::Document::parse(&st.svg).unwrap());
    assert!(t.iter().any(|x| x == "10 = FR+RR"));

    // report.html: every figure inline, both tables, the findings as read.
    let html = String::from_utf8(
        out.files
            .iter()
            .find(|(p, _)| p.as_os_str() == "report.html")
            .unwrap()
            .1
            .clone(),
    )
    .unwrap();
    assert_eq!(html.matches("<figure ").count(), 6);
    assert_eq!(html.matches("<svg ").count(), 6);
    assert_eq!(html.matches("<figcaption>").count(), 6);
    assert!(!html.contains("<script"), "the report has no script");
    assert!(!html.contains("http://") || !html.contains("src=\"http"));
    assert!(html.contains("id=\"paper-table1\""));
    assert!(html.contains("<td>410</td>"), "the paper's T column");
    assert!(html.contains("sensors unknown"));
    for f in &r.findings {
        assert!(html.contains(&format!("data-finding=\"{}\"", f.id)));
    }
    assert!(html.contains("data-finding=\"C6\" data-status=\"na\""));
    assert!(html.contains("data-finding=\"C1\" data-status=\"holds\""));
}

#[test]
fn a_single_run_draws_no_bands_and_shows_bare_values() {
    let dir = results_dir(1);
    let r = Results::read(dir.path()).unwrap();
    assert!(r.single_run());
    let out = render(dir.path()).unwrap();
    keep("runs1", &out.files);
    for f in &out.figures {
        assert!(
            f.series.iter().all(|s| s.kind != SeriesKind::Band),
            "{} has a band",
            f.file
        );
    }
    let e = out
        .figures
        .iter()
        .find(|f| f.file == "entropy.svg")
        .unwrap();
    assert_eq!(e.series.len(), 2);
    check_chart(e, r.policies.len(), &["H(S) state", "one run per policy"]);
    let html = String::from_utf8(
        out.files
            .iter()
            .find(|(p, _)| p.as_os_str() == "report.html")
            .unwrap()
            .1
            .clone(),
    )
    .unwrap();
    // One run: bare values, no "± –".
    assert!(!html.contains("± –"));
    let measures = &html[html.find("id=\"measures\"").unwrap()..];
    let measures = &measures[..measures.find("</table>").unwrap()];
    assert!(!measures.contains('±'), "{measures}");
}

#[test]
fn the_replay_embeds_every_move_compactly() {
    let dir = results_dir(2);
    let r = Results::read(dir.path()).unwrap();
    let html =
        entrobot_report::replay::replay_html(&r, entrobot_report::ReplaySource::Learning).unwrap();
    assert!(html.contains("\"n\":502"));
    assert!(html.len() < 60_000, "{} bytes for 502 moves", html.len());
    let p9 =
        entrobot_report::replay::replay_html(&r, entrobot_report::ReplaySource::Policy(9)).unwrap();
    assert!(p9.contains("\"n\":200"));
    let err = entrobot_report::replay::replay_html(&r, entrobot_report::ReplaySource::Policy(99))
        .unwrap_err()
        .to_string();
    assert!(err.contains("--policy 99"), "{err}");
}

fn corrupt(file: &str, edit: impl FnOnce(String) -> String) -> (tempfile::TempDir, String) {
    let dir = results_dir(2);
    let p = dir.path().join(file);
    let text = std::fs::read_to_string(&p).unwrap();
    std::fs::write(&p, edit(text)).unwrap();
    let err = match render(dir.path()) {
        Ok(_) => panic!("{file}: the edit was accepted"),
        Err(e) => e.to_string(),
    };
    (dir, err)
}

#[test]
fn malformed_directories_are_refused_with_file_and_line() {
    // A bad number on line 4 of summary.csv.
    let (_d, err) = corrupt("summary.csv", |t| {
        let mut lines: Vec<String> = t.lines().map(String::from).collect();
        let mut f: Vec<String> = lines[3].split(',').map(String::from).collect();
        f[8] = "x".into();
        lines[3] = f.join(",");
        lines.join("\n") + "\n"
    });
    assert!(err.contains("summary.csv: line 4"), "{err}");
    // A short row on line 3 of learning.csv.
    let (_d, err) = corrupt("learning.csv", |t| {
        let mut lines: Vec<String> = t.lines().map(String::from).collect();
        lines[2] = "1,2,3".into();
        lines.join("\n") + "\n"
    });
    assert!(err.contains("learning.csv: line 3"), "{err}");
    // An unknown action in policies.csv.
    let (_d, err) = corrupt("policies.csv", |t| t.replacen("RAND", "JUMP", 1));
    assert!(err.contains("policies.csv: line 2"), "{err}");
    // A missing column.
    let (_d, err) = corrupt("trajectories.csv", |t| t.replacen("heading", "bearing", 1));
    assert!(
        err.contains("trajectories.csv: line 1: no column `heading`"),
        "{err}"
    );
    // Broken JSON.
    let (_d, err) = corrupt("findings.json", |t| t.replacen("\"holds\"", "holds", 1));
    assert!(err.contains("findings.json: line"), "{err}");
    // A missing file.
    let dir = results_dir(2);
    std::fs::remove_file(dir.path().join("trajectories.csv")).unwrap();
    let Err(err) = render(dir.path()) else {
        panic!("a missing file was accepted")
    };
    let err = err.to_string();
    assert!(err.contains("trajectories.csv: cannot read"), "{err}");
}
