//! `report.html`: one self-contained page (inline SVG and CSS, no script, nothing fetched)
//! with the configuration, Table 1 beside the paper's, the measures, every figure and the
//! findings, all read from the results directory.

use std::fmt::Write;

use entrobot_lab::Measure;
use entrobot_sim::SensorState;

use crate::chart::inline_svg;
use crate::data::{MeasureSummary, Results};
use crate::figures::Figure;

/// Escapes text for HTML content and attribute values.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

/// The paper's Table 1, transcribed: policy number, `T`, and its actions in its states 0–6.
pub const PAPER_TABLE1: [(u32, u64, [&str; 7]); 8] = [
    (
        1,
        6,
        ["RAND", "RAND", "RAND", "RAND", "RAND", "RAND", "RAND"],
    ),
    (2, 2, ["F", "RAND", "RAND", "RAND", "RAND", "RAND", "RAND"]),
    (3, 3, ["F", "RAND", "RAND", "A", "RAND", "RAND", "RAND"]),
    (4, 2, ["F", "RAND", "A", "A", "RAND", "RAND", "RAND"]),
    (5, 1, ["F", "R", "A", "A", "RAND", "RAND", "RAND"]),
    (6, 52, ["F", "R", "A", "A", "F", "RAND", "RAND"]),
    (7, 26, ["F", "R", "L", "A", "F", "RAND", "RAND"]),
    (8, 410, ["F", "R", "L", "A", "F", "RAND", "F"]),
];

/// The paper's states 0–6 by sensor name where SPEC knows it (`None`: meaning unknown).
pub const PAPER_STATES: [Option<&str>; 7] = [
    Some("none"),
    Some("FL"),
    Some("FR"),
    Some("FL+FR"),
    None,
    None,
    None,
];

const CSS: &str = r#"
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:0 auto;max-width:1180px;padding:1em 1.5em 3em;color:#222;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{margin-top:2em;border-bottom:1px solid #ccc;padding-bottom:.2em}
table{border-collapse:collapse;font-size:.88em;margin:.6em 0}
th,td{border:1px solid #c8c8c8;padding:.25em .5em;text-align:center;white-space:nowrap}
th{background:#f0f0f0}td.rand{color:#999}td.l{text-align:left;white-space:normal}
.tables{display:grid;grid-template-columns:minmax(0,1fr) minmax(0,1fr);gap:1.5em;align-items:start}
.tables>div{min-width:0;overflow-x:auto}
@media (max-width:900px){.tables{grid-template-columns:minmax(0,1fr)}}
.sub{color:#777;font-size:.85em;display:block}
figure{margin:1.5em 0;padding:.6em;border:1px solid #ddd;background:#fff}
figure svg{max-width:100%;height:auto;display:block;margin:auto}
figcaption{font-size:.92em;color:#333;margin-top:.4em}
.holds{color:#0b6b2b;font-weight:600}.fails{color:#a11;font-weight:600}.na{color:#777;font-weight:600}
.wide{overflow-x:auto;max-width:100%;border:1px solid #ddd;scrollbar-gutter:stable}
.wide table{margin:0}.wide tr>:first-child{position:sticky;left:0;background:#fafafa;z-index:1}
.wide thead tr>:first-child{background:#f0f0f0}
td.spec{text-align:left;white-space:normal;min-width:14em;max-width:26em}td.spec code{word-break:break-word}
.note{color:#555;font-size:.9em}code{background:#f4f4f4;padding:0 .2em}
"#;

/// `mean ± half-width` with `d` decimals, or the bare value when there is no interval (a
/// single run).
fn fmt_est(e: &MeasureSummary, d: usize, first: bool) -> String {
    let mut s = match e.ci95 {
        Some(h) => format!("{:.d$} ± {h:.d$}", e.mean),
        None => format!("{:.d$}", e.mean),
    };
    if first {
        let _ = write!(s, "<span class=\"sub\">first run {:.d$}</span>", e.first);
    }
    s
}

fn flatten(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, String)>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, x, out);
            }
        }
        serde_json::Value::Null => out.push((prefix.to_string(), "unset (default)".into())),
        serde_json::Value::String(s) => out.push((prefix.to_string(), format!("\"{s}\""))),
        x => out.push((prefix.to_string(), x.to_string())),
    }
}

fn action_cell(a: &str) -> String {
    if a == "RAND" {
        "<td class=\"rand\">RAND</td>".into()
    } else {
        format!("<td>{}</td>", esc(a))
    }
}

fn our_table1(r: &Results) -> String {
    let states = r.learning_states();
    let mut s = String::new();
    s.push_str("<table id=\"table1\"><thead><tr><th>policy</th><th>first move</th><th>T</th>");
    for st in &states {
        let _ = write!(
            s,
            "<th>{}<span class=\"sub\">{}</span></th>",
            esc(&st.name()),
            st.bits()
        );
    }
    s.push_str("</tr></thead><tbody>");
    for p in &r.policies {
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td>",
            p.number, p.first_move, p.moves
        );
        for st in &states {
            s.push_str(&action_cell(&p.actions[st.index()]));
        }
        s.push_str("</tr>");
    }
    let total: u64 = r.policies.iter().map(|p| p.moves).sum();
    let _ = write!(
        s,
        "</tbody><tfoot><tr><td colspan=\"2\">sum of T</td><td>{total}</td><td colspan=\"{}\"></td></tr></tfoot></table>",
        states.len()
    );
    s
}

fn paper_table1() -> String {
    let mut s = String::new();
    s.push_str("<table id=\"paper-table1\"><thead><tr><th>policy</th><th>first move<span class=\"sub\">from T</span></th><th>T</th>");
    for (i, name) in PAPER_STATES.iter().enumerate() {
        let sub = name.map_or("sensors unknown".to_string(), |n| n.to_string());
        let _ = write!(s, "<th>P[{i}]<span class=\"sub\">{}</span></th>", esc(&sub));
    }
    s.push_str("</tr></thead><tbody>");
    let mut first = 0;
    for (n, t, acts) in PAPER_TABLE1 {
        let _ = write!(s, "<tr><td>{n}</td><td>{first}</td><td>{t}</td>");
        for a in acts {
            s.push_str(&action_cell(a));
        }
        s.push_str("</tr>");
        first += t;
    }
    let _ = write!(
        s,
        "</tbody><tfoot><tr><td colspan=\"2\">sum of T</td><td>{first}</td><td colspan=\"7\"></td></tr></tfoot></table>"
    );
    s
}

fn measures_table(r: &Results) -> String {
    let labels = [
        ("H_state", "H(S)", 3),
        ("H_action", "H(A)", 3),
        ("H_R0", "H(R0)", 3),
        ("H_R1", "H(R1)", 3),
        ("H_R2", "H(R2)", 3),
        ("total_reward", "total reward", 1),
    ];
    debug_assert!(
        labels
            .iter()
            .all(|(k, _, _)| Measure::ALL.iter().any(|m| m.key() == *k))
    );
    let mut s = String::from("<div class=\"wide\">");
    s.push_str("<table id=\"measures\"><thead><tr><th>policy</th><th>first move</th><th>T</th><th>runs</th>");
    for (_, l, _) in labels {
        let _ = write!(s, "<th>{l}</th>");
    }
    s.push_str("<th>predicted H(A)</th><th>predicted H(S)</th><th class=\"l\">actions (state=action)</th></tr></thead><tbody>");
    let many = r.manifest.config.evaluation.runs > 1;
    for row in &r.summary {
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            row.policy, row.first_move, row.moves, row.runs
        );
        for (k, _, d) in labels {
            let _ = write!(s, "<td>{}</td>", fmt_est(&row.get(k), d, many));
        }
        let spec = if row.spec.is_empty() {
            "rand"
        } else {
            &row.spec
        };
        let _ = write!(
            s,
            "<td>{:.3}</td><td>{:.3}</td><td class=\"spec\"><code>{}</code></td></tr>",
            row.predicted_h_action,
            row.predicted_h_state,
            esc(spec)
        );
    }
    s.push_str("</tbody></table></div>");
    s
}

fn findings_list(r: &Results) -> String {
    let mut s = String::from(
        "<table id=\"findings\"><thead><tr><th>finding</th><th>status</th><th class=\"l\">claim</th><th class=\"l\">evidence</th></tr></thead><tbody>",
    );
    for f in &r.findings {
        let (class, status) = match (f.applies, f.holds) {
            (false, _) | (true, None) => ("na", "does not apply"),
            (true, Some(true)) => ("holds", "holds"),
            (true, Some(false)) => ("fails", "does not hold"),
        };
        let _ = write!(
            s,
            "<tr data-finding=\"{}\" data-status=\"{class}\"><td>{}</td><td class=\"{class}\">{status}</td><td class=\"l\">{}</td><td class=\"l\">{}</td></tr>",
            esc(&f.id),
            esc(&f.id),
            esc(&f.claim),
            esc(&f.evidence)
        );
    }
    s.push_str("</tbody></table>");
    s
}

/// The trial index and the closing lines of `reproduce` (`findings.json`'s `trial` and
/// `comparison.lines`; absent in directories written before they existed).
fn trial_and_comparison(r: &Results) -> (Option<u64>, Vec<String>) {
    let lines = r
        .comparison
        .as_ref()
        .map_or_else(Vec::new, |c| c.lines.clone());
    (Some(r.trial), lines)
}

/// The whole `report.html`.
pub fn report_html(r: &Results, figures: &[Figure]) -> String {
    let m = &r.manifest;
    let (trial, closing) = trial_and_comparison(r);
    let trial = trial.map_or(String::new(), |t| format!(" · trial {t}"));
    let mut h = String::with_capacity(400_000);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>entrobot report — seed {seed}{trial}</title><style>{CSS}</style></head><body>\n\
         <h1>Does learning imply a decrease in the entropy of behaviour? (seed {seed}{trial})</h1>\
         <p>entrobot {ver} · seed <b id=\"seed\">{seed}</b>{trial} · learning trial of {lm} moves, \
         {np} policies · {runs} frozen run{plural} of {em} moves per policy. Every number on \
         this page is read from the results directory's files; nothing is recomputed.</p>\n",
        seed = m.seed,
        ver = esc(&m.version),
        lm = m.config.learning.moves,
        np = r.policies.len(),
        runs = m.config.evaluation.runs,
        plural = if m.config.evaluation.runs == 1 {
            ""
        } else {
            "s"
        },
        em = m.config.evaluation.moves,
    );
    h.push_str("<nav><a href=\"#config\">configuration</a> · <a href=\"#policies\">Table 1</a> · <a href=\"#measures-h\">measures</a> · <a href=\"#figures\">figures</a> · <a href=\"#findings-h\">findings</a> · <a href=\"replay.html\">replay of the learning trial</a></nav>\n");

    // Configuration.
    h.push_str("<h2 id=\"config\">Configuration</h2>");
    let mut kv = Vec::new();
    flatten(
        "",
        &serde_json::to_value(&m.config).unwrap_or_default(),
        &mut kv,
    );
    h.push_str(
        "<table id=\"configuration\"><thead><tr><th>key</th><th>value</th></tr></thead><tbody>",
    );
    for (k, v) in kv {
        let _ = write!(
            h,
            "<tr><td class=\"l\"><code>{}</code></td><td class=\"l\">{}</td></tr>",
            esc(&k),
            esc(&v)
        );
    }
    h.push_str("</tbody></table>");
    if !m.invocation.command_line.is_empty() {
        let _ = write!(
            h,
            "<p class=\"note\">Written by <code>{}</code>.</p>",
            esc(&m.invocation.command_line.join(" "))
        );
    }

    // Table 1.
    let _ = write!(
        h,
        "<h2 id=\"policies\">Table 1: the policy history</h2>\
         <p>Left (above, on a narrow screen): this trial's successive greedy policies (<code>policies.csv</code>), with the \
         move at which each took effect, <code>T</code> (moves in effect) and its action in each \
         of the {} states met in the learning trial (the other states are RAND in every policy; \
         <code>policies.csv</code> has all 16). States are named by their dark sensors; RAND \
         means a uniform draw over the five actions. Right (below): the paper's own Table 1, \
         transcribed: its states 1, 2, 3 are FL, FR, FL+FR (SPEC §2); the sensor meaning of its \
         states 4–8 is lost with its Figure 3, and its states 7 and 8 are not in its table \
         (always RAND); its first moves are the running sum of T.</p>\
         <div class=\"tables\"><div><h3>This trial (seed {})</h3>{}</div>\
         <div><h3>The paper</h3>{}</div></div>",
        r.learning_states().len(),
        m.seed,
        our_table1(r),
        paper_table1()
    );

    // Measures.
    let _ = write!(
        h,
        "<h2 id=\"measures-h\">Measures per policy</h2><p>From <code>summary.csv</code>: each \
         policy frozen and run {} time{} for {} moves from the start pose; entropies in bits, \
         total reward in points{}{}. Predicted entropies assume the \
         states met in the learning trial are met uniformly.</p>{}",
        m.config.evaluation.runs,
        if m.config.evaluation.runs == 1 {
            ""
        } else {
            "s"
        },
        m.config.evaluation.moves,
        if m.config.evaluation.runs == 1 {
            ": each cell is the value of the single run (the paper's protocol)"
        } else {
            ", as mean ± 95% half-width"
        },
        if m.config.evaluation.runs > 1 {
            ", with the first run's value (the paper's protocol) below"
        } else {
            ""
        },
        measures_table(r)
    );

    // Figures.
    h.push_str("<h2 id=\"figures\">Figures</h2>");
    for f in figures {
        let id = f.file.trim_end_matches(".svg");
        let _ = write!(
            h,
            "<figure id=\"fig-{id}\" data-file=\"figures/{}\">{}<figcaption><b>{}.</b> {} \
             <span class=\"note\">(<code>figures/{}</code>, <code>figures/{}</code>)</span></figcaption></figure>",
            f.file,
            inline_svg(&f.svg),
            esc(&f.title),
            esc(&f.caption),
            f.file,
            f.png_file()
        );
    }

    // Findings.
    let _ = write!(
        h,
        "<h2 id=\"findings-h\">Findings (SPEC §9)</h2><p>The paper's claims as the lab decided \
         them for this trial (<code>findings.json</code>). “Higher” means higher by more than \
         two standard errors of the difference. One trial is a sample of one.</p>{}",
        findings_list(r)
    );
    if !closing.is_empty() {
        h.push_str("<div id=\"comparison\">");
        for l in &closing {
            let _ = write!(h, "<p>{}</p>", esc(l));
        }
        h.push_str("</div>");
    }
    h.push('\n');
    let states: Vec<String> = SensorState::all().map(|s| s.name()).collect();
    let _ = write!(
        h,
        "<p class=\"note\">States are the bitmask FL = 1, FR = 2, RL = 4, RR = 8: {}.</p></body></html>",
        states
            .iter()
            .enumerate()
            .map(|(i, n)| format!("{i} = {}", esc(n)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    h.push('\n');
    h
}
