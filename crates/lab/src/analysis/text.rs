//! The text `entrobot analyze` prints: per column, per ordered pair, then the measures asked
//! for beyond the defaults.

use super::Analysis;
use super::extended::bits;
use super::sampling::{MIN_OBSERVATIONS_PER_STATE, Sampling, Undersampled};

impl Analysis {
    /// `entrobot analyze`'s text for the file named `file`: every value in bits, four
    /// decimals; a value estimated from fewer than [`MIN_OBSERVATIONS_PER_STATE`]
    /// observations per joint state is marked `*` and counted in a closing note.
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
        let mark = |flag: Option<&Sampling>| match flag {
            Some(f) => format!(
                "*  ({} joint states, {} observations)",
                f.joint_states, f.observations
            ),
            None => String::new(),
        };
        for name in &self.order {
            let c = &self.columns[name];
            let one = |key: &str| match c.undersampled.get(key) {
                Some(Undersampled::One(f)) => Some(*f),
                _ => None,
            };
            let _ = writeln!(s, "\n{name} ({} labels)", c.alphabet);
            let est: Vec<String> = c
                .entropy
                .iter()
                .map(|(k, v)| format!("{k} {v:.4}"))
                .collect();
            let _ = writeln!(
                s,
                "  H            {}{}",
                est.join(", "),
                mark(one("entropy").as_ref())
            );
            let blocks_flags = match c.undersampled.get("block_entropy") {
                Some(Undersampled::Blocks(b)) => b.clone(),
                _ => Vec::new(),
            };
            let blocks: Vec<String> = c
                .block_entropy
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    let star = blocks_flags.get(i).is_some_and(Option::is_some);
                    format!("{v:.4}{}", if star { "*" } else { "" })
                })
                .collect();
            let _ = writeln!(
                s,
                "  H(1..{})      {}",
                c.block_entropy.len(),
                blocks.join(" ")
            );
            let _ = writeln!(
                s,
                "  entropy rate {:.4}{}",
                c.entropy_rate,
                mark(one("entropy_rate").as_ref())
            );
            let _ = writeln!(
                s,
                "  active info  {:.4}{}",
                c.active_information,
                mark(one("active_information").as_ref())
            );
            let _ = writeln!(
                s,
                "  excess       {:.4}{}",
                c.excess_entropy,
                mark(one("excess_entropy").as_ref())
            );
            if let Some(p) = &c.predictive_information {
                let _ = writeln!(
                    s,
                    "  predictive   {:.4} (past {}, future {}){}",
                    p.value,
                    p.past,
                    p.future,
                    mark(one("predictive_information").as_ref())
                );
            }
        }
        if !self.pairs.is_empty() {
            let w = self
                .pairs
                .keys()
                .map(|k| k.chars().count())
                .max()
                .unwrap_or(0)
                .max(11);
            let given = !self.conditions.is_empty();
            if given {
                let names: Vec<String> = self.conditions.iter().map(|c| format!("`{c}`")).collect();
                let _ = writeln!(s, "\nTE(a->b|c): given {}", names.join(", "));
            }
            let _ = writeln!(
                s,
                "\n{:<w$} I(a;b)    H(b|a)    TE(a->b){}",
                "pair",
                if given { "  TE(a->b|c)" } else { "" }
            );
            for (name, p) in &self.pairs {
                let cell = |key: &str, v: f64| {
                    let star = if p.undersampled.contains_key(key) {
                        "*"
                    } else {
                        " "
                    };
                    format!("{v:.4}{star}")
                };
                let conditional = match p.conditional_transfer_entropy {
                    Some(v) => format!("   {}", cell("conditional_transfer_entropy", v)),
                    None if given => "   -".to_string(),
                    None => String::new(),
                };
                let _ = writeln!(
                    s,
                    "{name:<w$} {}   {}   {}{conditional}",
                    cell("mutual_information", p.mutual_information),
                    cell("conditional_entropy", p.conditional_entropy),
                    cell("transfer_entropy", p.transfer_entropy)
                );
            }
            if self.pairs.values().any(|p| p.relative_entropy.is_some()) {
                let _ = writeln!(
                    s,
                    "\ndivergence of the label distributions (P: a's, Q: b's; labels matched by name)"
                );
                let _ = writeln!(s, "{:<w$} D(P||Q)   H(P,Q)", "pair");
                for (name, p) in &self.pairs {
                    if let (Some(d), Some(h)) = (p.relative_entropy, p.cross_entropy) {
                        let _ = writeln!(s, "{name:<w$} {:<9} {}", bits(d), bits(h));
                    }
                }
            }
        }
        if let Some(g) = &self.integration {
            let names: Vec<String> = g.columns.iter().map(|c| format!("`{c}`")).collect();
            let _ = writeln!(
                s,
                "\nintegration of {}: {:.4}{}",
                names.join(", "),
                g.integration,
                mark(g.undersampled.as_ref())
            );
            let _ = writeln!(
                s,
                "  evidence over {} partitioning{}: mean minimum {:.4}, mean maximum {:.4}; {:.1}% of rows with a positive minimum",
                g.partitionings,
                if g.partitionings == 1 { "" } else { "s" },
                g.evidence_min_mean,
                g.evidence_max_mean,
                100.0 * g.integrated_fraction
            );
        }
        if self.columns.values().any(|c| !c.undersampled.is_empty())
            || self.pairs.values().any(|p| !p.undersampled.is_empty())
            || self
                .integration
                .as_ref()
                .is_some_and(|g| g.undersampled.is_some())
        {
            let _ = writeln!(
                s,
                "\n* undersampled: fewer than {MIN_OBSERVATIONS_PER_STATE} observations per joint state (the product of the variables' alphabets); such values are biased (entropies low, informations high)"
            );
        }
        s
    }
}
