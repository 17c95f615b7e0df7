//! Terminal tables: the paper's Table 1, the measures table and the findings, readable in a
//! 100-column terminal.

use comfy_table::{ContentArrangement, Table, presets::UTF8_FULL_CONDENSED};
use entrobot_sim::{Policy, PolicyHistory, SensorState};

use crate::config::ExperimentConfig;
use crate::experiment::{EvaluationSummary, Reproduction};
use crate::findings::Finding;
use crate::measures::{Measure, SequenceMeasure};
use crate::stats::Estimate;

fn table(width: u16) -> Table {
    let mut t = Table::new();
    t.load_preset(UTF8_FULL_CONDENSED)
        .set_content_arrangement(ContentArrangement::Dynamic)
        .set_width(width);
    t
}

/// Table 1: each policy's number, first move, `T` and its action for every state seen in the
/// learning trial (`visited`), by state name.
pub fn policy_table(history: &PolicyHistory, visited: &[bool]) -> String {
    let seen: Vec<SensorState> = SensorState::all().filter(|s| visited[s.index()]).collect();
    let mut t = table(100);
    let mut header = vec!["policy".to_string(), "first".into(), "T".into()];
    header.extend(seen.iter().map(|s| s.name()));
    t.set_header(header);
    for r in &history.records {
        let mut row = vec![
            r.number.to_string(),
            r.first_move.to_string(),
            r.moves.to_string(),
        ];
        row.extend(seen.iter().map(|&s| r.policy.robot_label(s).to_string()));
        t.add_row(row);
    }
    t.to_string()
}

/// The most decimals [`mean_pm`] prints.
const MAX_DECIMALS: usize = 6;

/// `mean±h` (or the mean alone when there is no interval) with at least `decimals`
/// decimals, and more when the half-width needs them to show its first digit (`2.310±0.002`,
/// not `2.31±0.00`).
pub fn mean_pm(e: &Estimate, decimals: usize) -> String {
    match e.half_width() {
        Some(h) => {
            let mut d = decimals;
            while d < MAX_DECIMALS && h > 0.0 && h < 0.5 * 10f64.powi(-(d as i32)) {
                d += 1;
            }
            format!("{:.*}±{:.*}", d, e.mean, d, h)
        }
        None => format!("{:.*}", decimals, e.mean),
    }
}

/// The decimals of measure `m` in the measures tables of `reproduce` and `evaluate` (more
/// when a half-width needs them): 2 for entropies, 1 for the total reward.
pub fn decimals(m: Measure) -> usize {
    if m == Measure::TotalReward { 1 } else { 2 }
}

/// `over N frozen run(s) of M moves`, and what the values are: the interval is named only
/// when there is one (more than one run).
pub fn runs_caption(runs: u64, moves: u64) -> (String, &'static str) {
    let what = if runs == 1 {
        "entropies in bits, total reward in points"
    } else {
        "mean ± 95% half-width; entropies in bits, total reward in points"
    };
    let plural = if runs == 1 { "" } else { "s" };
    (format!("{runs} frozen run{plural} of {moves} moves"), what)
}

/// The measures table: per policy, every entropy and the total reward as `mean ± h` over the
/// runs, and the predicted `H(A)`.
pub fn measures_table(rep: &Reproduction) -> String {
    let mut t = table(100);
    let order = [
        Measure::HState,
        Measure::HAction,
        Measure::HR0,
        Measure::HR1,
        Measure::HR2,
        Measure::TotalReward,
    ];
    let mut header = vec!["policy".to_string()];
    header.extend(order.iter().map(|m| m.label().to_string()));
    header.push("pred H(A)".into());
    t.set_header(header);
    for p in &rep.policies {
        let mut row = vec![p.record.number.to_string()];
        for m in order {
            row.push(mean_pm(&p.evaluation.estimate(m), decimals(m)));
        }
        row.push(format!("{:.2}", p.prediction.h_action));
        t.add_row(row);
    }
    t.to_string()
}

/// The measures beyond the paper's (`reproduce --wide`): per policy the mean over runs of
/// every [`SequenceMeasure`], in two tables that fit 100 columns (intervals are in
/// `summary.csv`). Empty when the runs kept no sequences.
pub fn sequence_tables(rep: &Reproduction) -> String {
    let all = SequenceMeasure::ALL;
    let halves = [&all[..7], &all[7..]];
    let mut out = String::new();
    for half in halves {
        let mut t = table(100);
        let mut header = vec!["policy".to_string()];
        header.extend(half.iter().map(|m| m.label()));
        t.set_header(header);
        for p in &rep.policies {
            let mut row = vec![p.record.number.to_string()];
            for &m in half {
                match p.evaluation.sequence_estimate(m) {
                    Some(e) => row.push(format!("{:.2}", e.mean)),
                    None => return String::new(),
                }
            }
            t.add_row(row);
        }
        out.push_str(&t.to_string());
        out.push('\n');
    }
    out
}

/// The findings, each with its verdict, its claim and the numbers that decide it, wrapped
/// to 100 columns.
pub fn findings_text(findings: &[Finding]) -> String {
    let mut s = String::new();
    for f in findings {
        let verdict = match f.holds {
            Some(true) => "holds",
            Some(false) => "does not hold",
            None => "does not apply",
        };
        s.push_str(&wrap(
            &format!("{:<4} ", f.id),
            &format!("{verdict}: {}", f.claim),
            100,
            5,
        ));
        s.push_str(&wrap("     ", &f.evidence, 100, 5));
    }
    s
}

/// `prefix` then the words of `text`, broken at spaces into lines of at most `width`
/// characters (a single longer word stays whole); continuation lines are indented by
/// `indent` spaces; every line ends with a newline.
fn wrap(prefix: &str, text: &str, width: usize, indent: usize) -> String {
    let mut out = String::new();
    let mut line = prefix.to_string();
    let mut fresh = true;
    for word in text.split_whitespace() {
        let len = line.chars().count();
        if !fresh && len + 1 + word.chars().count() > width {
            out.push_str(&line);
            out.push('\n');
            line = " ".repeat(indent);
            fresh = true;
        }
        if !fresh {
            line.push(' ');
        }
        line.push_str(word);
        fresh = false;
    }
    out.push_str(&line);
    out.push('\n');
    out
}

/// `entrobot evaluate`'s text: every measure as mean ± 95% half-width (the mean alone over
/// one run), with the precision of `reproduce`'s table, then the fraction of moves spent in
/// each state seen.
pub fn evaluation_text(
    config: &ExperimentConfig,
    policy: &Policy,
    eval: impl Into<EvaluationSummary>,
) -> String {
    let eval: EvaluationSummary = eval.into();
    let (runs, what) = runs_caption(config.evaluation.runs, config.evaluation.moves);
    let mut s = format!(
        "Policy {} over {runs} (seed {}): {what}\n\n",
        policy.robot_spec(),
        config.seed
    );
    for m in Measure::ALL {
        s.push_str(&format!(
            "  {:<8} {}\n",
            m.label(),
            mean_pm(&eval.estimate(m), decimals(m))
        ));
    }
    s.push_str("\nState frequencies:\n");
    let total: u64 = eval.state_counts.iter().sum();
    for st in SensorState::all().filter(|st| eval.state_counts[st.index()] > 0) {
        s.push_str(&format!(
            "  {:<12} {:.4}\n",
            st.name(),
            eval.state_counts[st.index()] as f64 / total as f64
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::{mean_pm, runs_caption, wrap};
    use crate::stats::Estimate;

    #[test]
    fn half_widths_show_their_first_digit() {
        let e = Estimate::of([2.3085, 2.3115, 2.3100, 2.3130, 2.3070]);
        let h = e.half_width().unwrap();
        assert!(h > 0.001 && h < 0.004, "{h}");
        assert_eq!(mean_pm(&e, 2), format!("{:.3}±{:.3}", e.mean, h));
        let wide = Estimate::of([1.0, 2.0, 3.0]);
        assert_eq!(
            mean_pm(&wide, 2),
            format!("2.00±{:.2}", wide.half_width().unwrap())
        );
        assert_eq!(mean_pm(&Estimate::of([3.1]), 2), "3.10");
        assert_eq!(mean_pm(&Estimate::of([1.0, 1.0]), 2), "1.00±0.00");
    }

    #[test]
    fn one_run_is_one_run_without_an_interval() {
        let (runs, what) = runs_caption(1, 200);
        assert_eq!(runs, "1 frozen run of 200 moves");
        assert!(!what.contains("half-width"));
        let (runs, what) = runs_caption(100, 200);
        assert_eq!(runs, "100 frozen runs of 200 moves");
        assert!(what.contains("mean ± 95% half-width"));
    }

    #[test]
    fn wraps_at_spaces() {
        let w = wrap("C1   ", "holds: some words that go on and on", 16, 5);
        for l in w.lines() {
            assert!(l.chars().count() <= 16, "{l:?}");
        }
        assert!(w.starts_with("C1   holds: some"));
        assert_eq!(w.split_whitespace().count(), 9);
    }
}
