//! The derived files of a study or sweep: every CSV, summary and JSON, staged as one set from
//! the records in unit order (for [`super::finish`] and [`super::merge`]).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::aggregate::{Aggregator, FINDING_IDS};
use super::answer;
use super::record::{FORMAT, Header, RECORDS_FILE, RecordsReader, TrialRecord, encode_line};
use super::{Job, JobKind, Shard, StudyError};
use crate::measures::Measure;
use crate::results::study as files;
use crate::results::{Invocation, MANIFEST, TOOL, Transaction};

/// Moves a trial simulated: its learning moves and every move of every evaluation run.
pub(super) fn trial_moves(config: &crate::config::ExperimentConfig, r: &TrialRecord) -> u64 {
    config.learning.moves
        + r.policies.len() as u64 * config.evaluation.runs * config.evaluation.moves
}

/// What [`super::finish`] and [`super::merge`] wrote.
#[derive(Debug, Clone)]
pub struct Finished {
    /// The job.
    pub job: Job,
    /// The printed summary.
    pub summary: String,
    /// The summary as JSON (the findings and the rest; `--json` prints it).
    pub json: serde_json::Value,
    /// Moves simulated by the trials these files aggregate: every learning move and every
    /// move of every evaluation run.
    pub simulated_moves: u64,
}

#[derive(Serialize)]
struct StudyManifest<'a> {
    tool: &'static str,
    version: &'static str,
    #[serde(flatten)]
    build: crate::provenance::Build,
    kind: JobKind,
    trials_per_point: u64,
    points: usize,
    units: u64,
    /// Learning and evaluation moves simulated for these trials.
    simulated_moves: u64,
    /// The units these files aggregate (`null` for a whole job).
    shard: Option<Shard>,
    job: &'a Job,
    invocation: Invocation,
}

fn finding_cell(f: Option<bool>) -> &'static str {
    match f {
        Some(true) => "1",
        Some(false) => "0",
        None => "",
    }
}

fn trial_row(r: &TrialRecord) -> Vec<String> {
    let mut row = vec![
        r.trial.to_string(),
        r.n_policies().to_string(),
        r.settle_move.to_string(),
        r.final_policy.clone(),
    ];
    row.extend(r.findings.iter().map(|&f| finding_cell(f).to_string()));
    row.push((r.paper_like as u8).to_string());
    row.extend(r.last().means.iter().map(f64::to_string));
    row
}

fn csv_err(path: &Path, e: csv::Error) -> StudyError {
    StudyError::new(format!("cannot write {}: {e}", path.display()))
}

fn stage_rows(
    st: &mut Transaction,
    name: &str,
    header: &[String],
    rows: Vec<Vec<String>>,
) -> Result<(), StudyError> {
    st.csv(name, |w| {
        w.write_record(header)?;
        for r in rows {
            w.write_record(&r)?;
        }
        Ok(())
    })?;
    Ok(())
}

/// A CSV streamed into the staged file `name`, its header written: the path it will have in
/// `out` (for messages) and the writer.
fn stream_csv(
    st: &mut Transaction,
    out: &Path,
    name: &str,
    header: &[String],
) -> Result<(PathBuf, csv::Writer<BufWriter<File>>), StudyError> {
    let path = out.join(name);
    let mut w = csv::Writer::from_writer(BufWriter::new(st.stream(name)?));
    w.write_record(header).map_err(|e| csv_err(&path, e))?;
    Ok((path, w))
}

#[allow(clippy::too_many_arguments)]
pub(super) fn stage_all(
    st: &mut Transaction,
    readers: Vec<(PathBuf, RecordsReader)>,
    job: &Job,
    shard: Shard,
    out: &Path,
    invocation: Invocation,
    restage_records: bool,
) -> Result<Finished, StudyError> {
    let sweep = job.kind == JobKind::Sweep;
    let keys = job.param_keys();
    let trials_name = if sweep {
        files::SWEEP_TRIALS
    } else {
        files::TRIALS
    };
    let trials_header = if sweep {
        files::sweep_trial_columns(&keys)
    } else {
        files::trial_columns()
    };
    let (trials_path, mut trials_csv) = stream_csv(st, out, trials_name, &trials_header)?;
    // The per-trial effects (model §10), streamed beside the trials in the same order.
    let (effects_name, effects_header) = if sweep {
        (files::SWEEP_EFFECTS, files::sweep_effects_columns(&keys))
    } else {
        (files::EFFECTS_CSV, files::effects_columns())
    };
    let (effects_path, mut effects_csv) = stream_csv(st, out, effects_name, &effects_header)?;
    let ladders = (0..job.points.len())
        .map(|i| job.ladder(i))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| StudyError::new(e.to_string()))?;
    let records_path = out.join(RECORDS_FILE);
    let mut records = if restage_records {
        let mut w = BufWriter::new(st.stream(RECORDS_FILE)?);
        let h = Header {
            format: FORMAT.to_string(),
            job: job.clone(),
            shard,
        };
        w.write_all(encode_line(&h).as_bytes())
            .map_err(|e| io_err(&records_path, e))?;
        Some(w)
    } else {
        None
    };

    let mut all_rungs: Vec<u64> = ladders.iter().flatten().copied().collect();
    all_rungs.sort_unstable();
    all_rungs.dedup();

    // Per point: one aggregator at a time (units are point-major).
    let mut done: Vec<(usize, Aggregator)> = Vec::new();
    let mut current: Option<(usize, Aggregator)> = None;
    let mut point_rows: Vec<Vec<String>> = Vec::new();
    let mut point_finding_rows: Vec<Vec<String>> = Vec::new();
    let mut point_power_rows: Vec<Vec<String>> = Vec::new();
    let mut summary = String::new();
    let mut simulated_moves = 0u64;
    // A sweep's `--json`: per point, what `study --json` prints for a study.
    let per_point = std::cell::RefCell::new(Vec::new());
    let close = |(p, agg): (usize, Aggregator),
                 done: &mut Vec<(usize, Aggregator)>,
                 point_rows: &mut Vec<Vec<String>>,
                 point_finding_rows: &mut Vec<Vec<String>>,
                 point_power_rows: &mut Vec<Vec<String>>,
                 summary: &mut String| {
        if sweep {
            let params: Vec<String> = job.points[p]
                .params
                .iter()
                .map(|x| x.value.clone())
                .collect();
            let mut row = point_row(p, &params, &agg);
            row.extend(answer::point_cells(agg.power_effects(), &all_rungs));
            point_rows.push(row);
            for row in agg.findings_rows(false) {
                let mut r = vec![p.to_string()];
                r.extend(params.iter().cloned());
                r.extend(row);
                point_finding_rows.push(r);
            }
            for row in agg.power_effects().power_rows() {
                let mut r = vec![p.to_string()];
                r.extend(params.iter().cloned());
                r.extend(row);
                point_power_rows.push(r);
            }
            summary.push_str(&point_summary(job, p, &agg));
            let mut doc = agg.summary_json(job.points[p].config.seed);
            doc["point"] = serde_json::json!(p);
            doc["params"] = job.points[p]
                .params
                .iter()
                .map(|x| {
                    // The value's TOML text is JSON for numbers, booleans and strings.
                    let v = serde_json::from_str(&x.value).unwrap_or(serde_json::json!(x.value));
                    (x.key.clone(), v)
                })
                .collect::<serde_json::Map<_, _>>()
                .into();
            per_point.borrow_mut().push(doc);
        } else {
            done.push((p, agg));
        }
    };
    for (dir, mut reader) in readers {
        let s = reader.header().shard;
        while let Some(r) = reader.next_record()? {
            if let Some(w) = records.as_mut() {
                w.write_all(encode_line(&r).as_bytes())
                    .map_err(|e| io_err(&records_path, e))?;
            }
            if current.as_ref().is_none_or(|(p, _)| *p != r.point) {
                if let Some(c) = current.take() {
                    close(
                        c,
                        &mut done,
                        &mut point_rows,
                        &mut point_finding_rows,
                        &mut point_power_rows,
                        &mut summary,
                    );
                }
                let moves = job.points[r.point].config.learning.moves;
                let ladder = ladders[r.point].clone();
                current = Some((r.point, Aggregator::new(moves, ladder)));
            }
            let (_, agg) = current.as_mut().expect("set above");
            agg.push(&r);
            simulated_moves += trial_moves(&job.points[r.point].config, &r);
            let mut row: Vec<String> = Vec::with_capacity(trials_header.len());
            if sweep {
                row.push(r.point.to_string());
                row.extend(job.points[r.point].params.iter().map(|x| x.value.clone()));
            }
            row.extend(trial_row(&r));
            trials_csv
                .write_record(&row)
                .map_err(|e| csv_err(&trials_path, e))?;
            let mut row: Vec<String> = Vec::with_capacity(effects_header.len());
            if sweep {
                row.push(r.point.to_string());
                row.extend(job.points[r.point].params.iter().map(|x| x.value.clone()));
            }
            row.push(r.trial.to_string());
            row.extend(answer::effect_cells(&r));
            effects_csv
                .write_record(&row)
                .map_err(|e| csv_err(&effects_path, e))?;
        }
        if reader.next_unit() != s.end {
            return Err(StudyError::new(format!(
                "{}: shard {}/{} is incomplete: {} of its {} trials are recorded (finish it with --resume {})",
                dir.display(),
                s.index,
                s.count,
                reader.next_unit() - s.start,
                s.len(),
                dir.display()
            )));
        }
    }
    if let Some(c) = current.take() {
        close(
            c,
            &mut done,
            &mut point_rows,
            &mut point_finding_rows,
            &mut point_power_rows,
            &mut summary,
        );
    }
    let mut inner = effects_csv
        .into_inner()
        .map_err(|e| io_err(&effects_path, e.into_error()))?;
    inner.flush().map_err(|e| io_err(&effects_path, e))?;
    let mut inner = trials_csv
        .into_inner()
        .map_err(|e| io_err(&trials_path, e.into_error()))?;
    inner.flush().map_err(|e| io_err(&trials_path, e))?;
    if let Some(mut w) = records {
        w.flush().map_err(|e| io_err(&records_path, e))?;
    }

    let json;
    if sweep {
        stage_rows(
            st,
            files::POINTS,
            &files::point_columns(&keys, &all_rungs),
            point_rows,
        )?;
        stage_rows(
            st,
            files::POINT_FINDINGS,
            &files::point_finding_columns(&keys),
            point_finding_rows,
        )?;
        stage_rows(
            st,
            files::POINT_POWER,
            &files::point_power_columns(&keys),
            point_power_rows,
        )?;
        json = serde_json::json!({
            "points": job.points.len(),
            "trials_per_point": job.trials,
            "results": per_point.take(),
        });
    } else {
        let agg = match done.pop() {
            Some((_, a)) => a,
            None => Aggregator::new(job.points[0].config.learning.moves, ladders[0].clone()),
        };
        let findings = files::FINDING_COLUMNS.map(String::from).to_vec();
        let tables = [
            (
                files::POWER,
                files::power_columns(),
                agg.power_effects().power_rows(),
            ),
            (files::BY_TIME, files::stat_columns("t"), agg.by_time_rows()),
            (
                files::BY_STAGE,
                files::stat_columns("stage"),
                agg.by_stage_rows(),
            ),
            (files::FINDINGS, findings.clone(), agg.findings_rows(false)),
            (
                files::FINDINGS_PAPER_LIKE,
                findings,
                agg.findings_rows(true),
            ),
            (
                files::DISTRIBUTIONS,
                files::DISTRIBUTION_COLUMNS.map(String::from).to_vec(),
                agg.distribution_rows(),
            ),
            (
                files::FINAL_POLICIES,
                files::FINAL_POLICY_COLUMNS.map(String::from).to_vec(),
                agg.final_policy_rows(),
            ),
        ];
        for (name, header, rows) in tables {
            stage_rows(st, name, &header, rows)?;
        }
        let c = &job.points[0].config;
        summary = agg.summary_text(c.seed, c.evaluation.runs);
        json = agg.summary_json(c.seed);
        st.json(files::SUMMARY_JSON, &json)?;
    }
    st.bytes(files::SUMMARY_TXT, summary.as_bytes())?;
    st.json(
        MANIFEST,
        &StudyManifest {
            tool: TOOL,
            version: env!("CARGO_PKG_VERSION"),
            build: crate::provenance::BUILD,
            kind: job.kind,
            trials_per_point: job.trials,
            points: job.points.len(),
            units: job.units(),
            simulated_moves,
            shard: (shard != Shard::whole(job.units())).then_some(shard),
            job,
            invocation,
        },
    )?;
    Ok(Finished {
        job: job.clone(),
        simulated_moves,
        summary,
        json,
    })
}

fn point_row(p: usize, params: &[String], agg: &Aggregator) -> Vec<String> {
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
    let mut row = vec![p.to_string()];
    row.extend(params.iter().cloned());
    row.push(agg.trials().to_string());
    row.push(opt(agg.n_policies_estimate().map(|e| e.mean)));
    row.push(opt(agg.settle_estimate().map(|e| e.mean)));
    row.push((agg.paper_like_trials() as f64 / agg.trials() as f64).to_string());
    for c in agg.findings() {
        let ci = c.interval();
        row.extend([
            c.holds.to_string(),
            c.trials.to_string(),
            opt(c.fraction()),
            opt(ci.map(|x| x.0)),
            opt(ci.map(|x| x.1)),
        ]);
    }
    for m in Measure::ALL {
        match agg.final_estimate(m) {
            Some(e) => {
                let hw = e.half_width();
                row.extend([
                    e.mean.to_string(),
                    opt(e.sd),
                    opt(hw.map(|h| e.mean - h)),
                    opt(hw.map(|h| e.mean + h)),
                ]);
            }
            None => row.extend(std::iter::repeat_n(String::new(), 4)),
        }
    }
    row
}

fn point_summary(job: &Job, p: usize, agg: &Aggregator) -> String {
    let params: Vec<String> = job.points[p]
        .params
        .iter()
        .map(|x| format!("{} = {}", x.key, x.value))
        .collect();
    let fr: Vec<String> = FINDING_IDS
        .iter()
        .zip(agg.findings())
        .map(|(id, c)| match c.fraction() {
            Some(f) => format!("{id} {f:.2}"),
            None => format!("{id} n/a"),
        })
        .collect();
    let np = agg.n_policies_estimate().map_or(0.0, |e| e.mean);
    format!(
        "point {p} ({}): {} trials, {np:.2} policies, {} runs per policy; {}\n{}",
        params.join(", "),
        agg.trials(),
        agg.runs(),
        fr.join(", "),
        super::answer::point_line(agg.power_effects())
    )
}

pub(super) fn io_err(path: &Path, e: std::io::Error) -> StudyError {
    StudyError::new(format!("cannot write {}: {e}", path.display()))
}
