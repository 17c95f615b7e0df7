//! Backs `entrobot.env`: one robot stepped from Python (`RobotCore`, the engine of
//! `RobotEnv`), many robots stepped in one call (`vector`), and the renderings (`render`).

mod render;
mod vector;

use entrobot_sim::{
    Action, Environment, RobotWorld, SensorState, StreamKind, StreamPath, stream_seed,
};
use numpy::{PyArray3, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};

use crate::config::config_of;
use crate::errors::value_error;

/// `stream_seed(master, World, Learning { trial })`: the world stream of a learning trial.
#[pyfunction]
#[pyo3(signature = (master, trial=0))]
fn world_stream_seed(master: u64, trial: u64) -> u64 {
    stream_seed(master, StreamKind::World, StreamPath::Learning { trial })
}

fn action_of(a: &Bound<'_, PyAny>) -> PyResult<Action> {
    let i: i64 = a.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "action must be an integer 0..5 (0=F 1=L 2=R 3=A 4=N), not {}",
            a.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    usize::try_from(i)
        .ok()
        .and_then(Action::from_index)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "action {i} is not in Discrete(5): the actions are 0=F 1=L 2=R 3=A 4=N"
            ))
        })
}

/// One robot in its arena, stepped from Python: the engine of `entrobot.RobotEnv`.
#[pyclass(module = "entrobot._entrobot")]
struct RobotCore {
    world: RobotWorld,
    t: u64,
    max_moves: u64,
    record: bool,
    path: Vec<(f64, f64)>,
    names: Vec<Py<PyString>>,
}

impl RobotCore {
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = self.world.pose();
        let d = PyDict::new(py);
        d.set_item(pyo3::intern!(py, "x"), p.x)?;
        d.set_item(pyo3::intern!(py, "y"), p.y)?;
        d.set_item(pyo3::intern!(py, "heading"), p.heading)?;
        d.set_item(
            pyo3::intern!(py, "state_name"),
            self.names[self.world.state()].bind(py),
        )?;
        d.set_item(pyo3::intern!(py, "t"), self.t)?;
        Ok(d)
    }
}

#[pymethods]
impl RobotCore {
    /// A robot of the configuration given as JSON text; episodes are truncated after
    /// `max_moves` moves; `record` keeps the path for rendering.
    #[new]
    fn new(py: Python<'_>, config_json: &str, max_moves: u64, record: bool) -> PyResult<Self> {
        let config = config_of(config_json, "RobotEnv")?;
        let world = RobotWorld::new(&config.world).map_err(value_error)?;
        let names = SensorState::all()
            .map(|s| PyString::intern(py, &s.name()).unbind())
            .collect();
        Ok(RobotCore {
            world,
            t: 0,
            max_moves,
            record,
            path: Vec::new(),
            names,
        })
    }

    /// Puts the robot at its start with the world stream of learning trial 0 of `master`;
    /// returns `(obs, info)`.
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        master: u64,
    ) -> PyResult<(usize, Bound<'py, PyDict>)> {
        let s = self.world.reset(stream_seed(
            master,
            StreamKind::World,
            StreamPath::Learning { trial: 0 },
        ));
        self.t = 0;
        self.path.clear();
        if self.record {
            let p = self.world.pose();
            self.path.push((p.x, p.y));
        }
        Ok((s, self.info(py)?))
    }

    /// One move: `(obs, reward, terminated, truncated, info)`.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let a = action_of(action)?;
        let step = self.world.step_action(a);
        self.t += 1;
        if self.record {
            self.path.push((step.info.x, step.info.y));
        }
        let truncated = self.t >= self.max_moves;
        (step.state, step.reward, false, truncated, self.info(py)?).into_pyobject(py)
    }

    /// Moves made since the last reset.
    #[getter]
    fn t(&self) -> u64 {
        self.t
    }

    /// The current sensor state.
    #[getter]
    fn state(&self) -> usize {
        self.world.state()
    }

    /// The current pose `(x, y, heading)`.
    #[getter]
    fn pose(&self) -> (f64, f64, f64) {
        let p = self.world.pose();
        (p.x, p.y, p.heading)
    }

    /// The arena, the path since reset and the robot with its sensors as an RGB image
    /// (`height × width × 3`, `uint8`), `scale` pixels per cm.
    #[pyo3(signature = (scale=3.0))]
    fn render_rgb<'py>(&self, py: Python<'py>, scale: f64) -> PyResult<Bound<'py, PyArray3<u8>>> {
        if !(scale.is_finite() && scale > 0.0 && scale <= 20.0) {
            return Err(PyValueError::new_err(format!(
                "scale = {scale}: must be in (0, 20] pixels per cm"
            )));
        }
        let img = render::render_rgb(&self.world, &self.path, scale);
        let (h, w) = (img.height, img.width);
        numpy::PyArray1::from_vec(py, img.data)
            .reshape([h, w, 3])
            .map_err(value_error)
    }

    /// The arena as text: `#` border, `.` path, the robot's heading as an arrow.
    fn render_ansi(&self) -> String {
        render::render_ansi(&self.world, &self.path, self.t)
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<RobotCore>()?;
    m.add_class::<vector::VecCore>()?;
    m.add_function(wrap_pyfunction!(world_stream_seed, m)?)?;
    Ok(())
}
