//! Sweep plans: a grid (or a list of points) over dotted configuration keys, read from TOML
//! and checked whole — every point's configuration built by the configuration pipeline
//! ([`Sources`]: the base, the plan's `[config]`, the point) and validated — before any work.

use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use super::{Job, JobKind, Param, Point, StudyError};
use crate::config::{Origin, Sources, leaves};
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

/// A sweep plan that cannot be used: the plan file and what is wrong with it (a point's
/// configuration that cannot be used is a [`crate::config::ConfigError`] instead, naming
/// the point).
#[derive(Debug, thiserror::Error)]
#[error("{file}: {problem}")]
pub struct PlanError {
    /// The plan file.
    pub file: String,
    /// What is wrong.
    pub problem: PlanProblem,
}

/// What is wrong with a sweep plan.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanProblem {
    /// Not valid TOML, or an unknown top-level key.
    #[error("{0}")]
    Toml(String),
    /// `trials = 0`.
    #[error("trials: must be at least 1")]
    NoTrials,
    /// Both `[grid]` and `[[points]]`.
    #[error("give either a [grid] or a list of [[points]], not both")]
    GridAndPoints,
    /// Neither `[grid]` nor `[[points]]`.
    #[error("no [grid] and no [[points]]: nothing to sweep")]
    NothingToSweep,
    /// A `[grid]` with no key.
    #[error("grid: empty grid: no key to sweep")]
    EmptyGrid,
    /// A grid key whose value is not a list.
    #[error("grid.{key}: expected a list of values, e.g. {key} = [1, 2]")]
    NotAList {
        /// The swept key.
        key: String,
    },
    /// A grid key with an empty list.
    #[error("grid.{key}: empty list of values")]
    EmptyList {
        /// The swept key.
        key: String,
    },
    /// `points = []`.
    #[error("points: empty list of points")]
    NoPoints,
    /// A point that sets no key.
    #[error("points[{index}]: a point sets no key")]
    EmptyPoint {
        /// The point.
        index: usize,
    },
    /// A point that sets other keys than the first.
    #[error(
        "points[{index}]: sets keys {keys:?} but points[0] sets {first:?}; every point must set the same keys"
    )]
    DifferentKeys {
        /// The point.
        index: usize,
        /// Its keys.
        keys: Vec<String>,
        /// The first point's keys.
        first: Vec<String>,
    },
    /// `figure.x` is not swept.
    #[error("figure.x: {x} is not a swept key (swept: {})", swept.join(", "))]
    FigureNotSwept {
        /// The figure's x.
        x: String,
        /// The swept keys.
        swept: Vec<String>,
    },
    /// `figure.measure` is not a measure.
    #[error("figure.measure: unknown measure {measure} (one of {})", known.join(", "))]
    UnknownMeasure {
        /// The measure asked for.
        measure: String,
        /// The measures a figure may show.
        known: Vec<String>,
    },
    /// A grid of more points than a sweep may have (the message gives the sizes).
    #[error("{0}")]
    TooLarge(String),
    /// `figure.x` takes values that are not numbers.
    #[error("figure.x: {x} must take numeric values")]
    FigureNotNumeric {
        /// The figure's x.
        x: String,
    },
}

fn value_text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        v => v.to_string(),
    }
}

/// Reads and checks a sweep plan: `text` is the plan (named `origin` in errors), `base` the
/// configuration's layers under the plan (defaults, a `--config` file, the flags that apply
/// to every point), `trials` overrides the plan's `trials`. Every point's configuration is
/// `base`, then the plan's `[config]`, then the point's values.
pub fn parse_plan(
    text: &str,
    origin: &str,
    base: &Sources,
    trials: Option<u64>,
) -> Result<Plan, StudyError> {
    let err = |problem: PlanProblem| {
        StudyError::from(PlanError {
            file: origin.to_string(),
            problem,
        })
    };
    let file: PlanFile = toml::from_str(text)
        .map_err(|e| err(PlanProblem::Toml(e.message().trim().replace('\n', "; "))))?;
    let trials = trials.or(file.trials).unwrap_or(100);
    if trials == 0 {
        return Err(err(PlanProblem::NoTrials));
    }
    let mut base = base.clone();
    if let Some(c) = &file.config {
        base.table(
            c,
            Origin::Plan {
                file: origin.to_string(),
                point: None,
            },
        )?;
    }
    // The points as lists of (key, value).
    let combos: Vec<Vec<(String, Value)>> = match (&file.grid, &file.points) {
        (Some(_), Some(_)) => return Err(err(PlanProblem::GridAndPoints)),
        (None, None) => return Err(err(PlanProblem::NothingToSweep)),
        (Some(grid), None) => {
            let mut axes = leaves(grid);
            if axes.is_empty() {
                return Err(err(PlanProblem::EmptyGrid));
            }
            axes.sort_by(|a, b| a.0.cmp(&b.0));
            let mut lists = Vec::new();
            for (key, v) in axes {
                let list = match v {
                    Value::Array(a) => a,
                    _ => return Err(err(PlanProblem::NotAList { key })),
                };
                if list.is_empty() {
                    return Err(err(PlanProblem::EmptyList { key }));
                }
                lists.push((key, list));
            }
            // Sized before a point is built: a grid's product can exceed any memory.
            crate::limits::check_grid(lists.iter().map(|(_, l)| l.len()))
                .map_err(|e| err(PlanProblem::TooLarge(e.0)))?;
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
                return Err(err(PlanProblem::NoPoints));
            }
            let mut combos = Vec::new();
            for (index, p) in points.iter().enumerate() {
                let point = leaves(p);
                if point.is_empty() {
                    return Err(err(PlanProblem::EmptyPoint { index }));
                }
                combos.push(point);
            }
            let keys = |c: &Vec<(String, Value)>| -> Vec<String> {
                c.iter().map(|(k, _)| k.clone()).collect()
            };
            let first = keys(&combos[0]);
            if let Some((index, c)) = combos.iter().enumerate().find(|(_, c)| keys(c) != first) {
                return Err(err(PlanProblem::DifferentKeys {
                    index,
                    keys: keys(c),
                    first,
                }));
            }
            combos
        }
    };

    let mut points = Vec::with_capacity(combos.len());
    for (i, combo) in combos.iter().enumerate() {
        let desc: Vec<String> = combo.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        let at = Origin::Plan {
            file: origin.to_string(),
            point: Some((i, desc.join(", "))),
        };
        let mut sources = base.clone();
        sources.name(at.to_string());
        let table: Table = combo.iter().cloned().collect();
        let config = sources.table(&table, at)?.validate()?;
        points.push(Point {
            params: combo
                .iter()
                .map(|(k, v)| Param {
                    key: k.clone(),
                    value: value_text(v),
                })
                .collect(),
            config: config.into_config_as_given(),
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
            return Err(err(PlanProblem::FigureNotSwept { x, swept: keys }));
        }
        let measure = f.measure.unwrap_or_else(|| "C1".into());
        if !figure_measures().contains(&measure) {
            return Err(err(PlanProblem::UnknownMeasure {
                measure,
                known: figure_measures(),
            }));
        }
        let numeric = combos.iter().all(|c| {
            c.iter()
                .any(|(k, v)| k == &x && (v.is_integer() || v.is_float()))
        });
        if !numeric && explicit_figure {
            return Err(err(PlanProblem::FigureNotNumeric { x }));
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
        parse_plan(text, "plan.toml", &Sources::new(), None)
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
        let mut base = Sources::new();
        base.set("seed", 9, Origin::Flag("--seed".into())).unwrap();
        let p = parse_plan(
            "[[points]]\n\"world.forward_stop\" = \"both\"\n[[points]]\n\"world.forward_stop\" = \"first\"\n[figure]\nx = \"world.forward_stop\"\n",
            "p",
            &base,
            Some(4),
        );
        // A non-numeric x cannot be drawn.
        let e = p.unwrap_err();
        assert!(matches!(
            e,
            StudyError::Plan(PlanError {
                problem: PlanProblem::FigureNotNumeric { .. },
                ..
            })
        ));
        assert!(e.to_string().contains("figure.x"));
        let p = parse_plan(
            "[[points]]\nseed = 3\n[[points]]\nseed = 4\n",
            "p",
            &base,
            Some(4),
        )
        .unwrap();
        assert_eq!(p.job.trials, 4);
        assert_eq!(p.job.points[1].config.seed, 4);
        // Unswept, the flag's seed holds at every point.
        let p = parse_plan("[grid]\nlearning.moves = [10, 20]\n", "p", &base, None).unwrap();
        assert!(p.job.points.iter().all(|p| p.config.seed == 9));
        assert_eq!(p.job.trials, 100);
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
