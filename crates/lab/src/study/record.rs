//! Per-trial records: what a trial contributes to every aggregate, its derived fields
//! (paper-like, settle move, the policy in effect at a move), and the checksummed line format
//! of `records.jsonl`.

use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use entrobot_sim::{Policy, PolicyRecord, SensorState};
use serde::{Deserialize, Serialize};

use super::{Job, Shard, StudyError};
use crate::config::ExperimentConfig;
use crate::effects::{EFFECT_COUNT, Effect, PolicyRuns, power_findings, trial_effects_with};
use crate::experiment::reproduce_inner;
use crate::measures::Measure;

/// The records file of a study, sweep or shard directory.
pub const RECORDS_FILE: &str = crate::results::study::RECORDS;

/// The format tag of the header line.
pub const FORMAT: &str = "entrobot-records/2";

/// One evaluated policy of a trial, as the aggregates need it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PolicySummary {
    /// The first move it was in effect.
    pub first_move: u64,
    /// The mean of each measure over its frozen runs, indexed by [`Measure::index`].
    pub means: [f64; Measure::COUNT],
}

/// One trial of a job: everything an aggregate reads of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// The unit index (the record's tag; unit order is file order).
    pub unit: u64,
    /// The point (0 for a study).
    pub point: usize,
    /// The trial index within the point (its model §8 stream index).
    pub trial: u64,
    /// The first move of the final policy.
    pub settle_move: u64,
    /// The number of policies in the learning history (with checkpoint evaluation, the
    /// evaluated `policies` are the checkpoints instead).
    pub history_len: usize,
    /// The final policy as a robot specification (`entrobot evaluate --policy`).
    pub final_policy: String,
    /// Whether the trial tells the paper's story ([`paper_like`]).
    pub paper_like: bool,
    /// C1, C2s, C2a, C3, C4, C5, C6 in that order: `None` when a finding does not apply.
    pub findings: [Option<bool>; 7],
    /// Every policy of the history, in order.
    pub policies: Vec<PolicySummary>,
    /// The findings (in `findings` order) decided on runs `0 … r−1` of every policy, for each
    /// rung `r` of the point's power ladder below its runs per policy (model §10); the rung at
    /// the runs per policy is `findings`.
    pub power: Vec<[Option<bool>; 7]>,
    /// The effects of model §10, in the order of [`crate::effects::EFFECTS`].
    pub effects: [Effect; EFFECT_COUNT],
}

impl TrialRecord {
    /// Runs unit `unit` (trial `trial` of point `point`, whose configuration is `config`):
    /// the single-trial protocol of `reproduce`, summarised, with its findings at each rung
    /// of `ladder` and its effects.
    pub fn run(
        config: &ExperimentConfig,
        unit: u64,
        point: usize,
        trial: u64,
        ladder: &[u64],
    ) -> TrialRecord {
        let rep = reproduce_inner(config, trial, false, false);
        let runs: Vec<PolicyRuns> = rep.policies.iter().map(PolicyRuns::of).collect();
        let power = power_findings(&runs, ladder, config.evaluation.runs);
        let all: Vec<_> = rep
            .policies
            .iter()
            .map(|p| p.evaluation.estimates())
            .collect();
        let effects = trial_effects_with(&runs, &all);
        let records = &rep.learning.history.records;
        let mut findings = [None; 7];
        for (slot, f) in findings.iter_mut().zip(&rep.findings) {
            *slot = f.holds;
        }
        TrialRecord {
            unit,
            point,
            trial,
            settle_move: rep.learning.history.last().first_move,
            history_len: records.len(),
            final_policy: rep.learning.history.last().policy.robot_spec(),
            paper_like: paper_like(records),
            findings,
            policies: rep
                .policies
                .iter()
                .map(|p| PolicySummary {
                    first_move: p.record.first_move,
                    means: p.evaluation.estimates().map(|e| e.mean),
                })
                .collect(),
            power,
            effects,
        }
    }

    /// The number of policies in the learning history.
    pub fn n_policies(&self) -> usize {
        self.history_len
    }

    /// The final policy's summary.
    pub fn last(&self) -> &PolicySummary {
        self.policies
            .last()
            .expect("a trial has at least one policy")
    }
}

/// The index (from 0) of the policy in effect at move `t`: the last whose first move is at
/// most `t`.
pub fn policy_at(policies: &[PolicySummary], t: u64) -> usize {
    policies.partition_point(|p| p.first_move <= t).max(1) - 1
}

/// The learning-time checkpoints of a trial of `moves` moves: every 10 moves below it
/// (`0, 10, …, 500` for 502 moves).
pub fn checkpoints(moves: u64) -> Vec<u64> {
    crate::experiment::checkpoints(moves)
}

const NONE: usize = 0;
const FL: usize = SensorState::FL as usize;
const FR: usize = SensorState::FR as usize;
const FL_FR: usize = (SensorState::FL | SensorState::FR) as usize;
const F: usize = 0;
const L: usize = 1;
const R: usize = 2;
const A: usize = 3;

/// One change of a policy history in one state: `(state, from, to)` (`None` is RAND).
pub type Change = (usize, Option<usize>, Option<usize>);

/// The paper's story (its Table 1): the changes of the states `none`, `FL+FR`, `FR` and `FL`,
/// in order.
pub const STORY: [Change; 5] = [
    (NONE, None, Some(F)),
    (FL_FR, None, Some(A)),
    (FR, None, Some(A)),
    (FL, None, Some(R)),
    (FR, Some(A), Some(L)),
];

/// Every change a history makes in the states `none`, `FL`, `FR` and `FL+FR` (the states of
/// [`STORY`]), in order ([`paper_like`] is whether they are exactly the story).
pub fn story_changes(history: &[PolicyRecord]) -> Vec<Change> {
    let mut changes = Vec::new();
    for w in history.windows(2) {
        for s in [NONE, FL, FR, FL_FR] {
            let (from, to) = (w[0].policy.get(s), w[1].policy.get(s));
            if from != to {
                changes.push((s, from, to));
            }
        }
    }
    changes
}

/// Whether a policy history tells the paper's story (its Table 1): the changes it makes in
/// the states `none`, `FL+FR`, `FR` and `FL` — ignoring every other state — are exactly, in
/// this order, `none` RAND→F, `FL+FR` RAND→A, `FR` RAND→A, `FL` RAND→R, then `FR` A→L, and no
/// other change in those four states follows. Changes in several of these states at one
/// policy change (possible only with `learner.update = "on-reward"`) are taken in bitmask
/// order.
pub fn paper_like(history: &[PolicyRecord]) -> bool {
    let policies: Vec<&Policy> = history.iter().map(|r| &r.policy).collect();
    let mut changes = Vec::new();
    for w in policies.windows(2) {
        for s in [NONE, FL, FR, FL_FR] {
            let (from, to) = (w[0].get(s), w[1].get(s));
            if from != to {
                changes.push((s, from, to));
                if changes.len() > STORY.len() {
                    return false;
                }
            }
        }
    }
    changes == STORY
}

/// The first line of a records file: the job, and the shard of it that the file holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// Always the records format this version writes (`FORMAT`).
    pub format: String,
    /// The job.
    pub job: Job,
    /// The units this file holds (the whole job for a single-machine run).
    pub shard: Shard,
}

/// FNV-1a, 64 bits: the per-line checksum.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// One line of a records file: the JSON of `value`, a tab, its checksum in hex, a newline.
pub fn encode_line(value: &impl Serialize) -> String {
    // Written once into a buffer the size of a typical trial's line (no regrowing, no copy
    // into a second string).
    let mut line = Vec::with_capacity(4096);
    serde_json::to_writer(&mut line, value).expect("records serialise");
    let sum = fnv1a(&line);
    line.push(b'\t');
    line.extend(
        (0..16)
            .rev()
            .map(|i| b"0123456789abcdef"[(sum >> (4 * i)) as usize & 15]),
    );
    line.push(b'\n');
    String::from_utf8(line).expect("JSON is UTF-8")
}

/// Reads a records file line by line, checking every line's checksum and that the units
/// follow each other from the shard's start. Any damage is an error naming the file and line.
///
/// The records after the header are read by a thread of their own, a few batches ahead of
/// the caller, and each batch's lines are checked and parsed side by side on the rayon pool
/// (a study's finish aggregates one record while the next are parsed); the caller sees them,
/// and any error, in file order as a line-by-line read gives them.
pub struct RecordsReader {
    path: String,
    line_no: u64,
    header: Header,
    next_unit: u64,
    /// The parsed records not yet taken, in file order (reversed: the next one last).
    ready: Vec<Result<TrialRecord, String>>,
    reading: Reading,
}

/// Where the records after the header come from.
enum Reading {
    /// Not asked for yet (a caller that reads only the header starts no thread).
    Idle(Lines),
    /// From the reading thread, in batches; `stop` asks it to end early.
    Thread {
        batches: Receiver<Vec<Result<TrialRecord, String>>>,
        stop: Arc<AtomicBool>,
        thread: JoinHandle<()>,
    },
    /// Every batch was taken.
    Done,
}

/// Records parsed per batch of the reading thread, and batches it may run ahead.
const BATCH: usize = 64;
const AHEAD: usize = 4;

/// A records file's lines, read one at a time and checked (each on its own, so that a batch
/// of them can be checked and parsed side by side).
struct Lines {
    path: String,
    reader: BufReader<std::io::Take<File>>,
    line_no: u64,
}

/// One line as read, end of line included, with its line number.
struct RawLine {
    line_no: u64,
    bytes: Vec<u8>,
}

impl RawLine {
    /// The line's JSON, once its end of line, UTF-8 and checksum check.
    fn json<'a>(&'a self, path: &str) -> Result<&'a str, String> {
        let at = || format!("{path}:{}", self.line_no);
        let Some((b'\n', body)) = self.bytes.split_last() else {
            return Err(format!(
                "{}: truncated record (no end of line): the records file is damaged",
                at()
            ));
        };
        let line = std::str::from_utf8(body).map_err(|_| {
            format!(
                "{}: corrupted record (not UTF-8): the records file is damaged",
                at()
            )
        })?;
        let (json, sum) = line.rsplit_once('\t').ok_or_else(|| {
            format!(
                "{}: corrupted record (no checksum): the records file is damaged",
                at()
            )
        })?;
        if u64::from_str_radix(sum, 16).ok() != Some(fnv1a(json.as_bytes())) || sum.len() != 16 {
            return Err(format!(
                "{}: corrupted record (checksum mismatch): the records file is damaged",
                at()
            ));
        }
        Ok(json)
    }

    /// The line's record, checked and parsed (not yet checked against the header).
    fn record(&self, path: &str) -> Result<TrialRecord, String> {
        serde_json::from_str(self.json(path)?)
            .map_err(|e| format!("{path}:{}: corrupted record: {e}", self.line_no))
    }
}

impl Lines {
    /// The next line as read, `None` at the end of the file.
    fn next_raw(&mut self) -> Result<Option<RawLine>, String> {
        let mut bytes = Vec::new();
        let n = self
            .reader
            .read_until(b'\n', &mut bytes)
            .map_err(|e| format!("cannot read {}: {e}", self.path))?;
        if n == 0 {
            return Ok(None);
        }
        self.line_no += 1;
        Ok(Some(RawLine {
            line_no: self.line_no,
            bytes,
        }))
    }

    /// The JSON of the next line, checked; `None` at the end of the file.
    fn next(&mut self) -> Result<Option<String>, String> {
        match self.next_raw()? {
            None => Ok(None),
            Some(raw) => Ok(Some(raw.json(&self.path)?.to_string())),
        }
    }

    /// Sends the records in batches until the end of the file (then an empty batch), the
    /// first error (the last record of its batch), `stop`, or a receiver that hangs up.
    ///
    /// A batch's lines are read in order, then checked and parsed side by side on the rayon
    /// pool (parsing is most of a study's finish on one thread); the batch keeps file order
    /// and ends at its first error, as reading line by line would.
    fn send_all(mut self, to: SyncSender<Vec<Result<TrialRecord, String>>>, stop: &AtomicBool) {
        use rayon::prelude::*;
        loop {
            let mut raw = Vec::with_capacity(BATCH);
            let (mut end, mut failed) = (false, None);
            while raw.len() < BATCH {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                match self.next_raw() {
                    Ok(None) => {
                        end = true;
                        break;
                    }
                    Ok(Some(line)) => raw.push(line),
                    Err(e) => {
                        failed = Some(e);
                        break;
                    }
                }
            }
            let mut batch: Vec<Result<TrialRecord, String>> =
                raw.par_iter().map(|l| l.record(&self.path)).collect();
            if let Some(first) = batch.iter().position(Result::is_err) {
                batch.truncate(first + 1);
            } else if let Some(e) = failed {
                batch.push(Err(e));
            }
            let failed = batch.last().is_some_and(Result::is_err);
            // Reversed, so that the receiver pops the next record off the end.
            batch.reverse();
            if (!batch.is_empty() && to.send(batch).is_err()) || failed {
                return;
            }
            if end {
                let _ = to.send(Vec::new());
                return;
            }
        }
    }
}

impl RecordsReader {
    /// Opens `DIR/records.jsonl` and reads its header.
    pub fn open(dir: &Path) -> Result<RecordsReader, StudyError> {
        Self::open_prefix(dir, u64::MAX)
    }

    /// Opens the first `len` bytes of `DIR/records.jsonl` and reads its header.
    pub fn open_prefix(dir: &Path, len: u64) -> Result<RecordsReader, StudyError> {
        let file = dir.join(RECORDS_FILE);
        let path = file.display().to_string();
        let f = File::open(&file).map_err(|e| {
            StudyError::new(format!(
                "{}: not a study, sweep or shard directory: cannot read {path}: {e}",
                dir.display()
            ))
        })?;
        let mut lines = Lines {
            path: path.clone(),
            reader: BufReader::new(std::io::Read::take(f, len)),
            line_no: 0,
        };
        let text = lines
            .next()
            .map_err(StudyError::new)?
            .ok_or_else(|| StudyError::new(format!("{path}: empty records file")))?;
        let header: Header = serde_json::from_str(&text).map_err(|e| {
            StudyError::new(format!("{path}:1: not an entrobot records header: {e}"))
        })?;
        if header.format != FORMAT {
            return Err(StudyError::new(format!(
                "{path}:1: unknown records format {:?} (expected {FORMAT})",
                header.format
            )));
        }
        Ok(RecordsReader {
            path,
            line_no: 1,
            next_unit: header.shard.start,
            header,
            ready: Vec::new(),
            reading: Reading::Idle(lines),
        })
    }

    /// The header.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The file's path, for messages.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The unit the next record must have (the count of records read so far, past the
    /// shard's start).
    pub fn next_unit(&self) -> u64 {
        self.next_unit
    }

    /// The lines read so far (the header included).
    pub fn lines(&self) -> u64 {
        self.line_no
    }

    /// The next parsed line from the reading thread (started on the first call), `None` at
    /// the end of the file.
    fn next_parsed(&mut self) -> Option<Result<TrialRecord, String>> {
        if let Some(r) = self.ready.pop() {
            return Some(r);
        }
        if matches!(self.reading, Reading::Idle(_)) {
            let Reading::Idle(lines) = std::mem::replace(&mut self.reading, Reading::Done) else {
                unreachable!("matched above")
            };
            let (to, batches) = sync_channel(AHEAD);
            let stop = Arc::new(AtomicBool::new(false));
            let flag = Arc::clone(&stop);
            match std::thread::Builder::new()
                .name("records".into())
                .spawn(move || lines.send_all(to, &flag))
            {
                Ok(thread) => {
                    self.reading = Reading::Thread {
                        batches,
                        stop,
                        thread,
                    }
                }
                Err(e) => return Some(Err(format!("cannot read {}: {e}", self.path))),
            }
        }
        let Reading::Thread { batches, .. } = &self.reading else {
            return None;
        };
        match batches.recv() {
            Ok(mut batch) if !batch.is_empty() => {
                let next = batch.pop();
                self.ready = batch;
                next
            }
            done => {
                // The end of the file (an empty batch); a thread that stopped before it sent
                // one (after the error it sent last, or a failure) ends the records with an
                // error rather than silently.
                self.stop_reading();
                done.is_err()
                    .then(|| Err(format!("cannot read {}: the reading stopped", self.path)))
            }
        }
    }

    /// Ends the reading thread, if any, and waits for it.
    fn stop_reading(&mut self) {
        if let Reading::Thread {
            batches,
            stop,
            thread,
        } = std::mem::replace(&mut self.reading, Reading::Done)
        {
            stop.store(true, Ordering::Relaxed);
            // Hang up first: a thread waiting to send sees it and ends.
            drop(batches);
            let _ = thread.join();
        }
    }

    /// The next record, `None` at the end of the file.
    pub fn next_record(&mut self) -> Result<Option<TrialRecord>, StudyError> {
        let Some(parsed) = self.next_parsed() else {
            return Ok(None);
        };
        self.line_no += 1;
        let rec = parsed.map_err(StudyError::new)?;
        let at = format!("{}:{}", self.path, self.line_no);
        let (point, trial) = self.header.job.unit(rec.unit);
        if rec.unit != self.next_unit
            || rec.unit >= self.header.shard.end
            || (rec.point, rec.trial) != (point, trial)
            || rec.policies.is_empty()
            || Some(rec.power.len() + 1) != self.header.job.ladder(point).ok().map(|l| l.len())
        {
            return Err(StudyError::new(format!(
                "{at}: record of unit {} where unit {} was expected: the records file is damaged",
                rec.unit, self.next_unit
            )));
        }
        self.next_unit += 1;
        Ok(Some(rec))
    }
}

impl Drop for RecordsReader {
    fn drop(&mut self) {
        self.stop_reading();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn history(changes: &[&[(usize, Option<usize>)]]) -> Vec<PolicyRecord> {
        let mut p = Policy::random(16);
        let mut out = vec![PolicyRecord {
            number: 1,
            first_move: 0,
            moves: 0,
            policy: p.clone(),
        }];
        for (i, c) in changes.iter().enumerate() {
            for &(s, a) in c.iter() {
                p.set(s, a);
            }
            out.push(PolicyRecord {
                number: i + 2,
                first_move: (i as u64 + 1) * 3,
                moves: 0,
                policy: p.clone(),
            });
        }
        out
    }

    const PAPER: [&[(usize, Option<usize>)]; 7] = [
        &[(NONE, Some(F))],
        &[(FL_FR, Some(A))],
        &[(FR, Some(A))],
        &[(FL, Some(R))],
        &[(4, Some(F))],
        &[(FR, Some(L))],
        &[(12, Some(F))],
    ];

    #[test]
    fn the_papers_table_1_is_paper_like() {
        let h = history(&PAPER);
        assert_eq!(h.len(), 8);
        assert!(paper_like(&h));
        // Changes in other states anywhere are ignored.
        let mut v = PAPER.to_vec();
        v.insert(0, &[(8, Some(L))]);
        v.push(&[(5, Some(R)), (8, None)]);
        assert!(paper_like(&history(&v)));
    }

    #[test]
    fn other_orders_or_extra_changes_are_not() {
        // FL before FR.
        let mut v = PAPER.to_vec();
        v.swap(2, 3);
        assert!(!paper_like(&history(&v)));
        // No FR A -> L.
        assert!(!paper_like(&history(&PAPER[..5])));
        // A later change of FL.
        let mut v = PAPER.to_vec();
        v.push(&[(FL, Some(L))]);
        assert!(!paper_like(&history(&v)));
        // A -> L in FR replaced by A -> R.
        let mut v = PAPER.to_vec();
        v[5] = &[(FR, Some(R))];
        assert!(!paper_like(&history(&v)));
        // none learns L instead of F.
        let mut v = PAPER.to_vec();
        v[0] = &[(NONE, Some(L))];
        assert!(!paper_like(&history(&v)));
        // A state that goes back to RAND counts as a change.
        let mut v = PAPER.to_vec();
        v.insert(1, &[(NONE, None)]);
        v.insert(2, &[(NONE, Some(F))]);
        assert!(!paper_like(&history(&v)));
        assert!(!paper_like(&history(&[])));
    }

    fn summaries(first_moves: &[u64]) -> Vec<PolicySummary> {
        first_moves
            .iter()
            .map(|&m| PolicySummary {
                first_move: m,
                means: [0.0; Measure::COUNT],
            })
            .collect()
    }

    #[test]
    fn policy_in_effect_at_checkpoints() {
        // The paper's Table 1: T = 6, 2, 3, 2, 1, 52, 26, 410.
        let p = summaries(&[0, 6, 8, 11, 13, 14, 66, 92]);
        let at: Vec<usize> = [0, 5, 6, 7, 10, 13, 14, 60, 66, 91, 92, 500]
            .iter()
            .map(|&t| policy_at(&p, t))
            .collect();
        assert_eq!(at, [0, 0, 1, 1, 2, 4, 5, 5, 6, 6, 7, 7]);
        assert_eq!(policy_at(&summaries(&[0]), 400), 0);
        let c = checkpoints(502);
        assert_eq!(c.len(), 51);
        assert_eq!((c[0], c[1], c[50]), (0, 10, 500));
        assert_eq!(checkpoints(500).last(), Some(&490));
        assert_eq!(checkpoints(1), [0]);
    }

    #[test]
    fn settle_move_is_the_final_policys_first_move() {
        let config = ExperimentConfig {
            evaluation: crate::config::EvaluationParams {
                runs: 2,
                moves: 50,
                ..Default::default()
            },
            ..ExperimentConfig::default()
        };
        let r = TrialRecord::run(&config, 0, 0, 0, &[1, 2]);
        let learning = crate::experiment::learning_trial(&config, 0);
        assert_eq!(r.settle_move, learning.history.last().first_move);
        assert_eq!(r.n_policies(), learning.history.records.len());
        assert_eq!(r.settle_move, r.last().first_move);
        assert_eq!(r.final_policy, learning.history.last().policy.robot_spec());
    }

    #[test]
    fn lines_round_trip_and_damage_is_caught() {
        let rec = TrialRecord {
            unit: 3,
            point: 0,
            trial: 3,
            settle_move: 92,
            history_len: 8,
            final_policy: "0=F".into(),
            paper_like: false,
            findings: [Some(true), Some(false), None, None, None, None, None],
            policies: summaries(&[0, 92]),
            power: vec![[Some(false), None, None, None, None, None, None]],
            effects: Default::default(),
        };
        let line = encode_line(&rec);
        assert!(line.ends_with('\n') && line.contains('\t'));
        let (json, sum) = line.trim_end().rsplit_once('\t').unwrap();
        assert_eq!(
            u64::from_str_radix(sum, 16).unwrap(),
            fnv1a(json.as_bytes())
        );
        let back: TrialRecord = serde_json::from_str(json).unwrap();
        assert_eq!(back, rec);
    }

    /// What the reading thread sends for the records lines `lines` (1-based line numbers
    /// after a header-less start): every record up to the first damaged line, then its error.
    fn read_all(lines: &[String]) -> Vec<Result<u64, String>> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("records.jsonl");
        std::fs::write(&path, lines.concat()).unwrap();
        let reader = Lines {
            path: "r".into(),
            reader: BufReader::new(std::io::Read::take(File::open(&path).unwrap(), u64::MAX)),
            line_no: 0,
        };
        let (to, from) = sync_channel(AHEAD);
        let stop = AtomicBool::new(false);
        std::thread::scope(|s| {
            s.spawn(|| reader.send_all(to, &stop));
            from.iter()
                .flat_map(|mut batch| {
                    batch.reverse();
                    batch
                })
                .map(|r| r.map(|rec| rec.unit))
                .collect()
        })
    }

    /// Batches are checked and parsed side by side, but come out in file order and end at
    /// the first damaged line, as a line-by-line read gives them: damage in the middle of a
    /// batch, two damaged lines in one batch, damage in a later batch, a cut last line.
    #[test]
    fn batches_keep_file_order_and_stop_at_the_first_damage() {
        let units = 3 * BATCH as u64 + 7;
        let lines: Vec<String> = (0..units)
            .map(|u| {
                encode_line(&TrialRecord {
                    unit: u,
                    point: 0,
                    trial: u,
                    settle_move: u,
                    history_len: 2,
                    final_policy: "0=F".into(),
                    paper_like: false,
                    findings: [None; 7],
                    policies: summaries(&[0, u]),
                    power: Vec::new(),
                    effects: Default::default(),
                })
            })
            .collect();
        let all = read_all(&lines);
        assert_eq!(all, (0..units).map(Ok).collect::<Vec<_>>());

        let damaged = |at: &[usize]| {
            let mut l = lines.clone();
            for &i in at {
                l[i] = l[i].replacen("\"settle_move\":", "\"settle_move\":1", 1);
            }
            read_all(&l)
        };
        for at in [
            vec![5],
            vec![BATCH + 9, BATCH + 3],
            vec![2 * BATCH + 40],
            vec![BATCH - 1],
            vec![BATCH],
        ] {
            let first = *at.iter().min().unwrap();
            let got = damaged(&at);
            assert_eq!(got.len(), first + 1, "damage at {at:?}");
            assert!(
                got[..first]
                    .iter()
                    .enumerate()
                    .all(|(u, r)| r == &Ok(u as u64))
            );
            let e = got[first].as_ref().unwrap_err();
            assert!(
                e.starts_with(&format!(
                    "r:{}: corrupted record (checksum mismatch)",
                    first + 1
                )),
                "{e}"
            );
        }

        let mut cut = lines.clone();
        let last = cut.last_mut().unwrap();
        last.truncate(last.len() - 30);
        let got = read_all(&cut);
        assert_eq!(got.len(), units as usize);
        assert!(
            got[units as usize - 1]
                .as_ref()
                .unwrap_err()
                .contains("truncated record")
        );
    }
}
