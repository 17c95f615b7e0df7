//! Sweep plans: a grid (or a list of points) over dotted configuration keys, read from TOML
//! and checked whole — every point's configuration parsed and validated by
//! [`ExperimentConfig`] — before any work.

use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use super::{Job, JobKind, Param, Point, StudyError};
use crate::config::ExperimentConfig;

/// The sweep's figure: `measure` against the swept key `x`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FigureSpec {
    /// A swept key with numeric values.
    pub x: String,
    /// A column of `points.csv` with an interval: `C1` … `C6`, `paper_like`, `n_policies`,
    /// `settle_move` or `final_<measure>` (`final_H_state`, `final_total_reward`, …).
    pub measure: String,
}

/// The measures a figure may show.
pub fn figure_measures() -> Vec<String> {
    let mut v: Vec<String> = super::FINDING_IDS.iter().map(|s| s.to_string()).collect();
    v.extend(["n_policies", "settle_move"].map(String::from));
    v.extend(
        crate::measures::Measure::ALL
            .iter()
            .map(|m| format!("final_{}", m.key())),
    );
    v
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanFile {
    trials: Option<u64>,
    config: Option<Table>,
    grid: Option<Table>,
    points: Option<Vec<Table>>,
    figure: Option<FigureFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FigureFile {
    x: Option<String>,
    measure: Option<String>,
}

/// A checked plan.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The job: one point per combination, each with its validated configuration.
    pub job: Job,
}

/// Sets the dotted `key` (such as `world.turn_noise_max`) of `table` to `value`, creating
/// sub-tables as needed.
pub fn set_dotted(table: &mut Table, key: &str, value: Value) -> Result<(), String> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(format!("{key}: not a configuration key"));
    }
    let mut t = table;
    for (i, part) in parts[..parts.len() - 1].iter().enumerate() {
        let entry = t
            .entry(part.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
        t = entry
            .as_table_mut()
            .ok_or_else(|| format!("{key}: {} is a value, not a section", parts[..=i].join(".")))?;
    }
    t.insert(parts[parts.len() - 1].to_string(), value);
    Ok(())
}

/// The leaves of `table` as dotted keys, in key order.
fn flatten(prefix: &str, table: &Table, out: &mut Vec<(String, Value)>) {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Table(t) => flatten(&key, t, out),
            v => out.push((key, v.clone())),
        }
    }
}

fn value_text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        v => v.to_string(),
    }
}

/// Reads and checks a sweep plan: `text` is the plan (named `origin` in errors), `base` the
/// base configuration as a TOML table (a `--config` file, or empty), `trials` and `seed`
/// override the plan's `trials` and every point's seed (unless the seed is swept).
pub fn parse_plan(
    text: &str,
    origin: &str,
    base: Table,
    trials: Option<u64>,
    seed: Option<u64>,
) -> Result<Plan, StudyError> {
    let err = |m: String| StudyError::new(format!("{origin}: {m}"));
    let file: PlanFile =
        toml::from_str(text).map_err(|e| err(e.message().trim().replace('\n', "; ")))?;
    let trials = trials.or(file.trials).unwrap_or(100);
    if trials == 0 {
        return Err(err("trials: must be at least 1".into()));
    }
    let mut base = base;
    if let Some(s) = seed {
        base.insert("seed".into(), Value::Integer(s as i64));
    }
    if let Some(c) = &file.config {
        let mut leaves = Vec::new();
        flatten("", c, &mut leaves);
        for (k, v) in leaves {
            set_dotted(&mut base, &k, v).map_err(|m| err(format!("config.{m}")))?;
        }
    }
    // The points as lists of (key, value).
    let combos: Vec<Vec<(String, Value)>> = match (&file.grid, &file.points) {
        (Some(_), Some(_)) => {
            return Err(err(
                "give either a [grid] or a list of [[points]], not both".into(),
            ));
        }
        (None, None) => {
            return Err(err("no [grid] and no [[points]]: nothing to sweep".into()));
        }
        (Some(grid), None) => {
            let mut axes = Vec::new();
            flatten("", grid, &mut axes);
            if axes.is_empty() {
                return Err(err("grid: empty grid: no key to sweep".into()));
            }
            axes.sort_by(|a, b| a.0.cmp(&b.0));
            let mut lists = Vec::new();
            for (k, v) in axes {
                let list = match v {
                    Value::Array(a) => a,
                    _ => {
                        return Err(err(format!(
                            "grid.{k}: expected a list of values, e.g. {k} = [1, 2]"
                        )));
                    }
                };
                if list.is_empty() {
                    return Err(err(format!("grid.{k}: empty list of values")));
                }
                lists.push((k, list));
            }
            let mut combos: Vec<Vec<(String, Value)>> = vec![Vec::new()];
            for (k, list) in &lists {
                combos = combos
                    .into_iter()
                    .flat_map(|c| {
                        list.iter().map(move |v| {
                            let mut c = c.clone();
                            c.push((k.clone(), v.clone()));
                            c
                        })
                    })
                    .collect();
            }
            combos
        }
        (None, Some(points)) => {
            if points.is_empty() {
                return Err(err("points: empty list of points".into()));
            }
            let mut combos = Vec::new();
            for (i, p) in points.iter().enumerate() {
                let mut leaves = Vec::new();
                flatten("", p, &mut leaves);
                if leaves.is_empty() {
                    return Err(err(format!("points[{i}]: a point sets no key")));
                }
                combos.push(leaves);
            }
            let keys = |c: &Vec<(String, Value)>| -> Vec<String> {
                c.iter().map(|(k, _)| k.clone()).collect()
            };
            let first = keys(&combos[0]);
            if let Some((i, c)) = combos.iter().enumerate().find(|(_, c)| keys(c) != first) {
                return Err(err(format!(
                    "points[{i}]: sets keys {:?} but points[0] sets {:?}; every point must set the same keys",
                    keys(c),
                    first
                )));
            }
            combos
        }
    };

    let mut points = Vec::with_capacity(combos.len());
    for (i, combo) in combos.iter().enumerate() {
        let mut t = base.clone();
        let desc: Vec<String> = combo.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        let at = format!("{origin}: point {i} ({})", desc.join(", "));
        for (k, v) in combo {
            set_dotted(&mut t, k, v.clone()).map_err(|m| StudyError::new(format!("{at}: {m}")))?;
        }
        let text = toml::to_string(&t).map_err(|e| StudyError::new(format!("{at}: {e}")))?;
        let config = ExperimentConfig::from_toml_str(&text, &at)
            .map_err(|e| StudyError::new(e.to_string()))?;
        config
            .validate(&at)
            .map_err(|e| StudyError::new(e.to_string()))?;
        points.push(Point {
            params: combo
                .iter()
                .map(|(k, v)| Param {
                    key: k.clone(),
                    value: value_text(v),
                })
                .collect(),
            config,
        });
    }

    let keys: Vec<String> = points[0].params.iter().map(|p| p.key.clone()).collect();
    // Without a [figure] table, a sweep over non-numeric values (learner kinds, say) simply
    // has no figure; a [figure] whose x is not numeric is an error.
    let explicit_figure = file.figure.is_some();
    let figure = {
        let f = file.figure.unwrap_or(FigureFile {
            x: None,
            measure: None,
        });
        let x = f.x.unwrap_or_else(|| keys[0].clone());
        if !keys.contains(&x) {
            return Err(err(format!(
                "figure.x: {x} is not a swept key (swept: {})",
                keys.join(", ")
            )));
        }
        let measure = f.measure.unwrap_or_else(|| "C1".into());
        if !figure_measures().contains(&measure) {
            return Err(err(format!(
                "figure.measure: unknown measure {measure} (one of {})",
                figure_measures().join(", ")
            )));
        }
        let numeric = combos.iter().all(|c| {
            c.iter()
                .any(|(k, v)| k == &x && (v.is_integer() || v.is_float()))
        });
        if !numeric && explicit_figure {
            return Err(err(format!("figure.x: {x} must take numeric values")));
        }
        numeric.then_some(FigureSpec { x, measure })
    };
    Ok(Plan {
        job: Job {
            kind: JobKind::Sweep,
            trials,
            points,
            figure,
            power_ladder: None,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(text: &str) -> Result<Plan, StudyError> {
        parse_plan(text, "plan.toml", Table::new(), None, None)
    }

    #[test]
    fn a_grid_is_the_product_of_its_lists() {
        let p = plan(
            "trials = 3\n[config]\nevaluation.runs = 2\n[grid]\n\"world.turn_noise_max\" = [0.0, 0.1]\nlearning.episode_length = [3, 5, 7]\n",
        )
        .unwrap();
        let j = &p.job;
        assert_eq!((j.trials, j.points.len(), j.units()), (3, 6, 18));
        // Keys sorted: learning.episode_length, then world.turn_noise_max (fastest).
        assert_eq!(
            j.param_keys(),
            ["learning.episode_length", "world.turn_noise_max"]
        );
        assert_eq!(j.points[1].config.world.turn_noise_max, 0.1);
        assert_eq!(j.points[1].config.learning.episode_length, 3);
        assert_eq!(j.points[5].config.learning.episode_length, 7);
        assert!(j.points.iter().all(|p| p.config.evaluation.runs == 2));
        assert_eq!(j.points[1].params[1].value, "0.1");
        assert_eq!(j.figure.as_ref().unwrap().x, "learning.episode_length");
    }

    #[test]
    fn points_and_overrides() {
        let p = parse_plan(
            "[[points]]\n\"world.forward_stop\" = \"both\"\n[[points]]\n\"world.forward_stop\" = \"first\"\n[figure]\nx = \"world.forward_stop\"\n",
            "p",
            Table::new(),
            Some(4),
            Some(9),
        );
        // A non-numeric x cannot be drawn.
        assert!(p.unwrap_err().to_string().contains("figure.x"));
        let p = parse_plan(
            "[[points]]\nseed = 3\n[[points]]\nseed = 4\n",
            "p",
            Table::new(),
            Some(4),
            Some(9),
        )
        .unwrap();
        assert_eq!(p.job.trials, 4);
        assert_eq!(p.job.points[1].config.seed, 4);
    }

    #[test]
    fn bad_plans_name_the_key() {
        let cases = [
            ("[grid]\n\"world.foo\" = [1.0]\n", "foo"),
            (
                "[grid]\n\"world.turn_noise_max\" = []\n",
                "grid.world.turn_noise_max",
            ),
            (
                "[grid]\n\"world.turn_noise_max\" = [-1.0]\n",
                "world.turn_noise_max",
            ),
            ("[grid]\n\"evaluation.runs\" = [0]\n", "evaluation.runs"),
            (
                "[grid]\n\"learning.episode_length\" = 3\n",
                "grid.learning.episode_length",
            ),
            ("[grid]\n", "empty grid"),
            ("trials = 5\n", "nothing to sweep"),
            ("trials = 0\n[grid]\nseed = [1]\n", "trials"),
            ("bogus = 1\n[grid]\nseed = [1]\n", "bogus"),
            (
                "[grid]\nseed = [1]\n[figure]\nx = \"world.turn_noise_max\"\n",
                "figure.x",
            ),
            (
                "[grid]\nseed = [1]\n[figure]\nmeasure = \"nope\"\n",
                "figure.measure",
            ),
            ("[grid]\n\"seed.x\" = [1]\n", "seed"),
            (
                "[config]\nworld.arena_width = 5.0\n[grid]\nseed = [1]\n",
                "world.robot_width",
            ),
        ];
        for (text, key) in cases {
            let e = plan(text).unwrap_err().to_string();
            assert!(e.contains(key), "{text:?}: {e}");
            assert!(e.starts_with("plan.toml"), "{e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }
}
