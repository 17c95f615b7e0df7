//! `VecCore`, the engine of `entrobot.RobotVectorEnv`: numpy arrays in and out, the robots
//! stepped inside Rust by the lane kernel (`entrobot_sim::lanes::RobotBatch`), bit for bit
//! what one `RobotWorld` per robot would do.

use entrobot_lab::limits;
use entrobot_sim::lanes::RobotBatch;
use entrobot_sim::{Action, RobotWorld, StreamKind, StreamPath, stream_seed};
use numpy::{PyReadonlyArray1, PyReadwriteArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::config::config_of;
use crate::errors::{check_memory, value_error};

/// `n` robots stepped in one call: the engine of `entrobot.RobotVectorEnv` (autoreset
/// `NEXT_STEP`: a robot whose episode ended is reset by the next `step`, its action ignored).
#[pyclass(module = "entrobot._entrobot")]
pub(crate) struct VecCore {
    batch: RobotBatch,
    t: Vec<u64>,
    needs_reset: Vec<bool>,
    max_moves: u64,
}

fn slice_mut<'a, T: numpy::Element>(
    a: &'a mut PyReadwriteArray1<'_, T>,
    n: usize,
    what: &str,
) -> PyResult<&'a mut [T]> {
    let s = a
        .as_slice_mut()
        .map_err(|_| PyValueError::new_err(format!("{what}: must be a contiguous array")))?;
    if s.len() != n {
        return Err(PyValueError::new_err(format!(
            "{what}: {} values for {n} robots",
            s.len()
        )));
    }
    Ok(s)
}

#[pymethods]
impl VecCore {
    #[new]
    fn new(config_json: &str, num_envs: usize, max_moves: u64) -> PyResult<Self> {
        let config = config_of(config_json, "RobotVectorEnv")?;
        let world = RobotWorld::new(&config.world).map_err(value_error)?;
        // Sized before any robot is made: a ValueError with the estimate where the robots
        // would not fit this machine's memory, rather than an abort of the interpreter.
        check_memory(&limits::python_vector_env(num_envs as u64))?;
        Ok(VecCore {
            batch: RobotBatch::new(&world, num_envs),
            t: vec![0; num_envs],
            needs_reset: vec![false; num_envs],
            max_moves,
        })
    }

    #[getter]
    fn num_envs(&self) -> usize {
        self.batch.len()
    }

    /// Resets every robot with its master seed; writes the observations and poses.
    fn reset(
        &mut self,
        seeds: PyReadonlyArray1<'_, u64>,
        mut obs: PyReadwriteArray1<'_, i64>,
        mut x: PyReadwriteArray1<'_, f64>,
        mut y: PyReadwriteArray1<'_, f64>,
        mut heading: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<()> {
        let n = self.batch.len();
        let seeds = seeds.as_slice().map_err(value_error)?;
        if seeds.len() != n {
            return Err(PyValueError::new_err(format!(
                "{} seeds for {n} robots",
                seeds.len()
            )));
        }
        let obs = slice_mut(&mut obs, n, "obs")?;
        let x = slice_mut(&mut x, n, "x")?;
        let y = slice_mut(&mut y, n, "y")?;
        let heading = slice_mut(&mut heading, n, "heading")?;
        for i in 0..n {
            let b = &mut self.batch;
            obs[i] = b.reset(
                i,
                stream_seed(
                    seeds[i],
                    StreamKind::World,
                    StreamPath::Learning { trial: 0 },
                ),
            ) as i64;
            let p = b.pose(i);
            (x[i], y[i], heading[i]) = (p.x, p.y, p.heading);
            self.t[i] = 0;
            self.needs_reset[i] = false;
        }
        Ok(())
    }

    /// One step of every robot; a robot whose episode ended at the previous step is reset with
    /// `pending_seeds[i]` instead (reward 0, not truncated). Returns how many robots
    /// were truncated by this step.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        actions: PyReadonlyArray1<'_, i64>,
        pending_seeds: PyReadonlyArray1<'_, u64>,
        mut obs: PyReadwriteArray1<'_, i64>,
        mut reward: PyReadwriteArray1<'_, f64>,
        mut truncated: PyReadwriteArray1<'_, bool>,
        mut x: PyReadwriteArray1<'_, f64>,
        mut y: PyReadwriteArray1<'_, f64>,
        mut heading: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<usize> {
        let n = self.batch.len();
        let actions = actions
            .as_slice()
            .map_err(|_| PyValueError::new_err("actions: must be a contiguous array"))?;
        let pending = pending_seeds.as_slice().map_err(value_error)?;
        if actions.len() != n || pending.len() != n {
            return Err(PyValueError::new_err(format!(
                "actions: {} values for {n} robots",
                actions.len()
            )));
        }
        if let Some(i) = (0..n).find(|&i| !self.needs_reset[i] && !(0..5).contains(&actions[i])) {
            return Err(PyValueError::new_err(format!(
                "actions[{i}] = {} is not in Discrete(5): the actions are 0=F 1=L 2=R 3=A 4=N",
                actions[i]
            )));
        }
        let obs = slice_mut(&mut obs, n, "obs")?;
        let reward = slice_mut(&mut reward, n, "reward")?;
        let truncated = slice_mut(&mut truncated, n, "truncated")?;
        let x = slice_mut(&mut x, n, "x")?;
        let y = slice_mut(&mut y, n, "y")?;
        let heading = slice_mut(&mut heading, n, "heading")?;
        // A robot being reset stands still this step (action N: no draw, no change), so
        // what the batch reports for it is its fresh start.
        for i in (0..n).filter(|&i| self.needs_reset[i]) {
            self.batch.reset(
                i,
                stream_seed(
                    pending[i],
                    StreamKind::World,
                    StreamPath::Learning { trial: 0 },
                ),
            );
        }
        let needs_reset = &self.needs_reset;
        self.batch.step_by(|i| match needs_reset[i] {
            true => Action::N,
            // Checked above: in 0..5.
            false => Action::ALL[actions[i] as usize],
        });
        self.batch.write_states(obs);
        self.batch.write_rewards(reward);
        self.batch.write_poses(x, y, heading);
        let mut count = 0;
        let max_moves = self.max_moves;
        for ((t, r), tr) in self.t.iter_mut().zip(&mut self.needs_reset).zip(truncated) {
            // A robot reset by this step starts again at move 0, not truncated.
            *t = if *r { 0 } else { *t + 1 };
            let done = !*r && *t >= max_moves;
            *tr = done;
            *r = done;
            count += done as usize;
        }
        Ok(count)
    }

    /// Moves made since each robot's last reset.
    fn moves(&self) -> Vec<u64> {
        self.t.clone()
    }
}
