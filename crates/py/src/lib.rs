//! Python bindings of entrobot (module `entrobot._entrobot`): the robot world as a
//! single and a vectorised environment core, the information measures of `entrobot-info` on
//! numpy arrays, and the lab's `learn`, `evaluate` and `reproduce`.
//!
//! The public Python API is the pure-Python package `entrobot` (`python/entrobot`), which wraps
//! these classes and functions; this module is its engine.

use entrobot_info::{self as info, Ensemble, Estimator, Symbol};
use entrobot_lab::analysis::{estimator_name, parse_estimator};
use entrobot_lab::config::ExperimentConfig;
use entrobot_lab::documents;
use entrobot_lab::experiment::{evaluate_policies, learning_trial, reproduce};
use entrobot_lab::measures::Measure;
use entrobot_sim::{
    Action, Environment, LearnerKind, LearnerParams, Policy, RobotWorld, SensorState, StreamKind,
    StreamPath, stream_seed,
};
use numpy::{
    PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyReadwriteArray1,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use serde_json::{Map, Value, json};

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

// ---------------------------------------------------------------------------------------------
// Configuration

/// Parses and validates a configuration given as JSON text of the TOML file's tables.
fn config_of(json_text: &str, origin: &str) -> PyResult<ExperimentConfig> {
    let value: Value = serde_json::from_str(json_text).map_err(value_error)?;
    let text = toml::to_string(&value).map_err(value_error)?;
    let mut config = ExperimentConfig::from_toml_str(&text, origin).map_err(value_error)?;
    config.validate(origin).map_err(value_error)?;
    config.learner = config.learner.resolved();
    Ok(config)
}

/// The configuration keys as `(section, key, kind)`, kind `float`, `int`, `str` or
/// `float-or-none`; top-level keys have section `""`.
#[pyfunction]
fn config_keys() -> Vec<(String, String, String)> {
    let d = serde_json::to_value(ExperimentConfig::default()).expect("serialisable");
    let kind_of = |v: &Value| match v {
        Value::Number(n) if n.is_f64() => "float",
        Value::Number(_) => "int",
        Value::String(_) => "str",
        Value::Bool(_) => "bool",
        _ => "float-or-none",
    };
    let mut keys = Vec::new();
    for (section, v) in d.as_object().expect("a table") {
        match v {
            Value::Object(m) if section != "learner" => {
                for (k, x) in m {
                    keys.push((section.clone(), k.clone(), kind_of(x).to_string()));
                }
            }
            Value::Object(_) => {}
            x => keys.push((String::new(), section.clone(), kind_of(x).to_string())),
        }
    }
    keys.push(("learner".into(), "kind".into(), "str".into()));
    let mut seen = std::collections::BTreeSet::new();
    for kind in LearnerKind::ALL {
        for &k in LearnerParams::keys(kind) {
            if seen.insert(k) {
                let t = match k {
                    "alpha" | "gamma" | "epsilon" | "epsilon_decay" | "initial_value" => "float",
                    _ => "str",
                };
                keys.push(("learner".into(), k.into(), t.into()));
            }
        }
    }
    keys
}

/// The validated configuration (JSON text in, JSON text out, learner resolved).
#[pyfunction]
fn validate_config(json_text: &str, origin: &str) -> PyResult<String> {
    let c = config_of(json_text, origin)?;
    serde_json::to_string(&c).map_err(value_error)
}

/// `stream_seed(master, World, Learning { trial })`: the world stream of a learning trial.
#[pyfunction]
#[pyo3(signature = (master, trial=0))]
fn world_stream_seed(master: u64, trial: u64) -> u64 {
    stream_seed(master, StreamKind::World, StreamPath::Learning { trial })
}

// ---------------------------------------------------------------------------------------------
// The single environment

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
        let img = render_rgb(&self.world, &self.path, scale);
        let (h, w) = (img.height, img.width);
        numpy::PyArray1::from_vec(py, img.data)
            .reshape([h, w, 3])
            .map_err(value_error)
    }

    /// The arena as text: `#` border, `.` path, the robot's heading as an arrow.
    fn render_ansi(&self) -> String {
        render_ansi(&self.world, &self.path, self.t)
    }
}

// ---------------------------------------------------------------------------------------------
// The vectorised environment

/// `n` robots stepped in one call: the engine of `entrobot.RobotVectorEnv` (autoreset
/// `NEXT_STEP`: a robot whose episode ended is reset by the next `step`, its action ignored).
#[pyclass(module = "entrobot._entrobot")]
struct VecCore {
    worlds: Vec<RobotWorld>,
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
        Ok(VecCore {
            worlds: vec![world; num_envs],
            t: vec![0; num_envs],
            needs_reset: vec![false; num_envs],
            max_moves,
        })
    }

    #[getter]
    fn num_envs(&self) -> usize {
        self.worlds.len()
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
        let n = self.worlds.len();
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
            let w = &mut self.worlds[i];
            obs[i] = w.reset(stream_seed(
                seeds[i],
                StreamKind::World,
                StreamPath::Learning { trial: 0 },
            )) as i64;
            let p = w.pose();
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
        let n = self.worlds.len();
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
        let mut count = 0;
        for i in 0..n {
            let w = &mut self.worlds[i];
            if self.needs_reset[i] {
                obs[i] = w.reset(stream_seed(
                    pending[i],
                    StreamKind::World,
                    StreamPath::Learning { trial: 0 },
                )) as i64;
                reward[i] = 0.0;
                truncated[i] = false;
                self.t[i] = 0;
                self.needs_reset[i] = false;
                let p = w.pose();
                (x[i], y[i], heading[i]) = (p.x, p.y, p.heading);
            } else {
                let s = w.step_action(Action::ALL[actions[i] as usize]);
                obs[i] = s.state as i64;
                reward[i] = s.reward;
                self.t[i] += 1;
                let done = self.t[i] >= self.max_moves;
                truncated[i] = done;
                self.needs_reset[i] = done;
                count += done as usize;
                (x[i], y[i], heading[i]) = (s.info.x, s.info.y, s.info.heading);
            }
        }
        Ok(count)
    }

    /// Moves made since each robot's last reset.
    fn moves(&self) -> Vec<u64> {
        self.t.clone()
    }
}

// ---------------------------------------------------------------------------------------------
// Rendering

struct Image {
    width: usize,
    height: usize,
    data: Vec<u8>,
}

const MARGIN_CM: f64 = 8.0;

impl Image {
    fn put(&mut self, px: i64, py: i64, c: [u8; 3]) {
        if px >= 0 && py >= 0 && (px as usize) < self.width && (py as usize) < self.height {
            let i = (py as usize * self.width + px as usize) * 3;
            self.data[i..i + 3].copy_from_slice(&c);
        }
    }
}

fn render_rgb(world: &RobotWorld, path: &[(f64, f64)], scale: f64) -> Image {
    let p = world.params();
    let (aw, ah) = (p.arena_width, p.arena_height);
    let width = ((aw + 2.0 * MARGIN_CM) * scale).ceil() as usize;
    let height = ((ah + 2.0 * MARGIN_CM) * scale).ceil() as usize;
    let mut img = Image {
        width,
        height,
        data: vec![45; width * height * 3],
    };
    // World (cm) to pixel: y up in the world, down in the image.
    let to_px = |x: f64, y: f64| ((x + MARGIN_CM) * scale, (ah + MARGIN_CM - y) * scale);
    for row in 0..height {
        for col in 0..width {
            let x = (col as f64 + 0.5) / scale - MARGIN_CM;
            let y = ah + MARGIN_CM - (row as f64 + 0.5) / scale;
            if (0.0..=aw).contains(&x) && (0.0..=ah).contains(&y) {
                img.put(col as i64, row as i64, [255, 255, 255]);
            }
        }
    }
    let line = |img: &mut Image, a: (f64, f64), b: (f64, f64), c: [u8; 3]| {
        let (ax, ay) = to_px(a.0, a.1);
        let (bx, by) = to_px(b.0, b.1);
        let n = ((bx - ax).abs().max((by - ay).abs()).ceil() as usize).max(1);
        for i in 0..=n {
            let f = i as f64 / n as f64;
            img.put((ax + f * (bx - ax)) as i64, (ay + f * (by - ay)) as i64, c);
        }
    };
    for w in path.windows(2) {
        line(&mut img, w[0], w[1], [60, 110, 220]);
    }
    // The robot: a filled square, its heading, its sensors (red on dark, green on white).
    let pose = world.pose();
    let (c, s) = (pose.heading.cos(), pose.heading.sin());
    let half = p.robot_width / 2.0;
    let corners: Vec<(f64, f64)> = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)]
        .iter()
        .map(|&(u, v): &(f64, f64)| {
            let (bx, by) = (u * half, v * half);
            let (wx, wy) = (pose.x + bx * c - by * s, pose.y + bx * s + by * c);
            to_px(wx, wy)
        })
        .collect();
    let (min_x, max_x) = corners
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.0), b.max(q.0)));
    let (min_y, max_y) = corners
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.1), b.max(q.1)));
    for py in (min_y.floor() as i64)..=(max_y.ceil() as i64) {
        for px in (min_x.floor() as i64)..=(max_x.ceil() as i64) {
            let (fx, fy) = (px as f64 + 0.5, py as f64 + 0.5);
            let mut sign = 0i32;
            let inside = (0..4).all(|k| {
                let (a, b) = (corners[k], corners[(k + 1) % 4]);
                let cross = (b.0 - a.0) * (fy - a.1) - (b.1 - a.1) * (fx - a.0);
                let sg = if cross >= 0.0 { 1 } else { -1 };
                if sign == 0 {
                    sign = sg;
                }
                sg == sign
            });
            if inside {
                img.put(px, py, [240, 160, 40]);
            }
        }
    }
    line(
        &mut img,
        (pose.x, pose.y),
        (pose.x + half * c, pose.y + half * s),
        [20, 20, 20],
    );
    let state = world.sensor_state().bits();
    let radius = (0.9 * scale).max(1.5);
    for (k, &(sx, sy)) in world.sensor_positions().iter().enumerate() {
        let colour = if state & (1 << k) != 0 {
            [220, 30, 30]
        } else {
            [30, 170, 60]
        };
        let (cx, cy) = to_px(sx, sy);
        let r = radius.ceil() as i64;
        for dy in -r..=r {
            for dx in -r..=r {
                if ((dx * dx + dy * dy) as f64) <= radius * radius {
                    img.put(cx as i64 + dx, cy as i64 + dy, colour);
                }
            }
        }
    }
    img
}

fn render_ansi(world: &RobotWorld, path: &[(f64, f64)], t: u64) -> String {
    let p = world.params();
    let (cols, rows) = (40usize, 24usize);
    let cell = |x: f64, y: f64| {
        let c = ((x / p.arena_width) * cols as f64)
            .floor()
            .clamp(0.0, cols as f64 - 1.0) as usize;
        let r = ((1.0 - y / p.arena_height) * rows as f64)
            .floor()
            .clamp(0.0, rows as f64 - 1.0) as usize;
        (r, c)
    };
    let mut grid = vec![vec![' '; cols]; rows];
    for &(x, y) in path {
        let (r, c) = cell(x, y);
        grid[r][c] = '.';
    }
    let pose = world.pose();
    let arrows = ['>', '^', '<', 'v'];
    let q = ((pose.heading / std::f64::consts::FRAC_PI_2).round() as usize) % 4;
    let (r, c) = cell(pose.x, pose.y);
    grid[r][c] = arrows[q];
    let mut s = String::new();
    s.push_str(&format!("+{}+\n", "-".repeat(cols)));
    for row in grid {
        s.push('|');
        s.extend(row);
        s.push_str("|\n");
    }
    s.push_str(&format!("+{}+\n", "-".repeat(cols)));
    s.push_str(&format!(
        "t={t} x={:.2} y={:.2} heading={:.3} state={}\n",
        pose.x,
        pose.y,
        pose.heading,
        world.sensor_state().name()
    ));
    s
}

// ---------------------------------------------------------------------------------------------
// Information measures

/// A 2-D C-contiguous array of symbols (one run per row), of one of three widths.
enum Data<'py> {
    U8(PyReadonlyArray2<'py, u8>),
    U32(PyReadonlyArray2<'py, u32>),
    U64(PyReadonlyArray2<'py, u64>),
}

fn data<'py>(a: &Bound<'py, PyAny>, what: &str) -> PyResult<Data<'py>> {
    if let Ok(x) = a.extract::<PyReadonlyArray2<'py, u8>>() {
        return Ok(Data::U8(x));
    }
    if let Ok(x) = a.extract::<PyReadonlyArray2<'py, u32>>() {
        return Ok(Data::U32(x));
    }
    if let Ok(x) = a.extract::<PyReadonlyArray2<'py, u64>>() {
        return Ok(Data::U64(x));
    }
    Err(PyTypeError::new_err(format!(
        "{what}: expected a 2-D uint8, uint32 or uint64 numpy array"
    )))
}

fn rows<'a, S: Symbol + numpy::Element>(a: &'a PyReadonlyArray2<'_, S>) -> PyResult<Vec<&'a [S]>> {
    let shape = a.shape();
    let (r, c) = (shape[0], shape[1]);
    let s = a
        .as_slice()
        .map_err(|_| PyValueError::new_err("the series must be a contiguous array"))?;
    if c == 0 {
        return Ok(vec![&s[..0]; r.max(1)]);
    }
    Ok(s.chunks(c).collect())
}

macro_rules! with_one {
    ($d:expr, |$e:ident| $body:expr) => {
        match &$d {
            Data::U8(a) => {
                let $e = Ensemble::new(rows(a)?);
                $body
            }
            Data::U32(a) => {
                let $e = Ensemble::new(rows(a)?);
                $body
            }
            Data::U64(a) => {
                let $e = Ensemble::new(rows(a)?);
                $body
            }
        }
    };
}

macro_rules! with_two {
    ($d1:expr, $d2:expr, |$e1:ident, $e2:ident| $body:expr) => {
        match (&$d1, &$d2) {
            (Data::U8(a), Data::U8(b)) => {
                let ($e1, $e2) = (Ensemble::new(rows(a)?), Ensemble::new(rows(b)?));
                $body
            }
            (Data::U32(a), Data::U32(b)) => {
                let ($e1, $e2) = (Ensemble::new(rows(a)?), Ensemble::new(rows(b)?));
                $body
            }
            (Data::U64(a), Data::U64(b)) => {
                let ($e1, $e2) = (Ensemble::new(rows(a)?), Ensemble::new(rows(b)?));
                $body
            }
            _ => Err(PyTypeError::new_err(
                "the two series must have the same dtype",
            )),
        }
    };
}

fn estimator(name: &str) -> PyResult<Estimator> {
    parse_estimator(name).ok_or_else(|| {
        let names: Vec<&str> = Estimator::ALL.iter().map(|&e| estimator_name(e)).collect();
        PyValueError::new_err(format!(
            "unknown estimator {name:?}: one of {}",
            names.join(", ")
        ))
    })
}

/// The names of the entropy estimators.
#[pyfunction]
fn estimators() -> Vec<&'static str> {
    Estimator::ALL.iter().map(|&e| estimator_name(e)).collect()
}

#[pyfunction]
fn entropy(x: &Bound<'_, PyAny>, estimator_name: &str) -> PyResult<f64> {
    let e = estimator(estimator_name)?;
    let d = data(x, "series")?;
    with_one!(d, |r| info::entropy_with(&r, e).map_err(value_error))
}

#[pyfunction]
fn block_entropy(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::block_entropy(&r, k).map_err(value_error))
}

#[pyfunction]
fn block_entropies(x: &Bound<'_, PyAny>, k: usize) -> PyResult<Vec<f64>> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::block_entropies(&r, k).map_err(value_error))
}

#[pyfunction]
fn block_entropy_rate(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::block_entropy_rate(&r, k).map_err(value_error))
}

#[pyfunction]
fn entropy_rate(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::entropy_rate(&r, k).map_err(value_error))
}

#[pyfunction]
fn active_info(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::active_information(&r, k).map_err(value_error))
}

#[pyfunction]
fn local_active_info(x: &Bound<'_, PyAny>, k: usize) -> PyResult<Vec<f64>> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::local_active_information(&r, k)
        .map_err(value_error))
}

#[pyfunction]
fn excess_entropy(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::excess_entropy(&r, k).map_err(value_error))
}

#[pyfunction]
fn mutual_info(x: &Bound<'_, PyAny>, y: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (a, b) = (data(x, "xs")?, data(y, "ys")?);
    with_two!(a, b, |p, q| info::mutual_information(&p, &q)
        .map_err(value_error))
}

#[pyfunction]
fn local_mutual_info(x: &Bound<'_, PyAny>, y: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let (a, b) = (data(x, "xs")?, data(y, "ys")?);
    with_two!(a, b, |p, q| info::local_mutual_information(&p, &q)
        .map_err(value_error))
}

/// `H(x | y)`.
#[pyfunction]
fn conditional_entropy(x: &Bound<'_, PyAny>, y: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (a, b) = (data(x, "xs")?, data(y, "ys")?);
    with_two!(a, b, |p, q| info::conditional_entropy(&p, &q)
        .map_err(value_error))
}

#[pyfunction]
fn transfer_entropy(
    source: &Bound<'_, PyAny>,
    target: &Bound<'_, PyAny>,
    k: usize,
) -> PyResult<f64> {
    let (a, b) = (data(source, "source")?, data(target, "target")?);
    with_two!(a, b, |p, q| info::transfer_entropy(&p, &q, k)
        .map_err(value_error))
}

#[pyfunction]
fn local_transfer_entropy(
    source: &Bound<'_, PyAny>,
    target: &Bound<'_, PyAny>,
    k: usize,
) -> PyResult<Vec<f64>> {
    let (a, b) = (data(source, "source")?, data(target, "target")?);
    with_two!(a, b, |p, q| info::local_transfer_entropy(&p, &q, k)
        .map_err(value_error))
}

// ---------------------------------------------------------------------------------------------
// The lab: learn, evaluate, reproduce (JSON text out, parsed by the Python side)

fn step_records(trial: &entrobot_sim::LearningTrial<entrobot_sim::Pose>) -> Vec<Value> {
    trial
        .steps
        .iter()
        .map(|s| {
            json!({
                "t": s.t,
                "x": s.before.x,
                "y": s.before.y,
                "heading": s.before.heading,
                "state": s.state,
                "state_name": SensorState::from_bits(s.state as u8).name(),
                "explore": s.explore,
                "action": Action::ALL[s.action].letter(),
                "reward": s.reward,
                "policy": s.policy,
            })
        })
        .collect()
}

/// One learning trial: the CLI's `learn --json` document plus every move (`steps`, the rows
/// of learning.csv).
#[pyfunction]
fn learn(py: Python<'_>, config_json: &str, trial: u64) -> PyResult<String> {
    let config = config_of(config_json, "learn")?;
    let doc = py.detach(|| {
        let t = learning_trial(&config, trial);
        let mut doc = documents::learning_document(&config, &t);
        doc["trial"] = json!(trial);
        doc["steps"] = json!(step_records(&t));
        doc
    });
    serde_json::to_string(&doc).map_err(value_error)
}

/// Frozen runs of one policy: the CLI's `evaluate --json` document plus every run's measures.
#[pyfunction]
fn evaluate(py: Python<'_>, policy: &str, config_json: &str) -> PyResult<String> {
    let policy = Policy::parse_robot(policy).map_err(|e| value_error(format!("policy: {e}")))?;
    let config = config_of(config_json, "evaluate")?;
    let doc = py.detach(|| {
        let eval = evaluate_policies(&config, 0, &[(0, &policy)])
            .pop()
            .expect("one policy in, one out");
        let runs: Vec<Value> = eval
            .runs
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let mut m = Map::new();
                m.insert("run".into(), json!(i));
                for x in Measure::ALL {
                    m.insert(x.key().into(), json!(r.get(x)));
                }
                Value::Object(m)
            })
            .collect();
        let mut doc = documents::evaluation_document(&config, &policy, &eval);
        doc["run_measures"] = json!(runs);
        doc
    });
    serde_json::to_string(&doc).map_err(value_error)
}

/// The paper's experiment: configuration, policy history, per-policy measures (records like
/// summary.csv), per-run measures (records like runs.csv), learning moves and the findings.
#[pyfunction]
fn reproduce_json(py: Python<'_>, config_json: &str, trial: u64) -> PyResult<String> {
    let config = config_of(config_json, "reproduce")?;
    let doc = py.detach(|| {
        let rep = reproduce(&config, trial);
        let mut summary = Vec::new();
        let mut runs = Vec::new();
        for p in &rep.policies {
            let mut m = Map::new();
            m.insert("policy".into(), json!(p.record.number));
            m.insert("first_move".into(), json!(p.record.first_move));
            m.insert("T".into(), json!(p.record.moves));
            m.insert("spec".into(), json!(p.record.policy.robot_spec()));
            for x in Measure::ALL {
                let e = p.evaluation.estimate(x);
                m.insert(
                    format!("{}_first", x.key()),
                    json!(p.evaluation.first().get(x)),
                );
                m.insert(format!("{}_mean", x.key()), json!(e.mean));
                m.insert(format!("{}_ci95", x.key()), json!(e.half_width()));
            }
            m.insert("predicted_H_action".into(), json!(p.prediction.h_action));
            summary.push(Value::Object(m));
            for (i, r) in p.evaluation.runs.iter().enumerate() {
                let mut m = Map::new();
                m.insert("policy".into(), json!(p.record.number));
                m.insert("run".into(), json!(i));
                for x in Measure::ALL {
                    m.insert(x.key().into(), json!(r.get(x)));
                }
                runs.push(Value::Object(m));
            }
        }
        json!({
            "config": serde_json::to_value(&rep.config).unwrap_or(Value::Null),
            "seed": rep.config.seed,
            "trial": rep.trial,
            "policies": documents::policy_records(&rep.learning.history),
            "summary": summary,
            "runs": runs,
            "learning": step_records(&rep.learning),
            "findings": serde_json::to_value(&rep.findings).unwrap_or(Value::Null),
        })
    });
    serde_json::to_string(&doc).map_err(value_error)
}

#[pymodule]
fn _entrobot(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<RobotCore>()?;
    m.add_class::<VecCore>()?;
    m.add_function(wrap_pyfunction!(config_keys, m)?)?;
    m.add_function(wrap_pyfunction!(validate_config, m)?)?;
    m.add_function(wrap_pyfunction!(world_stream_seed, m)?)?;
    m.add_function(wrap_pyfunction!(estimators, m)?)?;
    m.add_function(wrap_pyfunction!(entropy, m)?)?;
    m.add_function(wrap_pyfunction!(block_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(block_entropies, m)?)?;
    m.add_function(wrap_pyfunction!(block_entropy_rate, m)?)?;
    m.add_function(wrap_pyfunction!(entropy_rate, m)?)?;
    m.add_function(wrap_pyfunction!(active_info, m)?)?;
    m.add_function(wrap_pyfunction!(local_active_info, m)?)?;
    m.add_function(wrap_pyfunction!(excess_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(mutual_info, m)?)?;
    m.add_function(wrap_pyfunction!(local_mutual_info, m)?)?;
    m.add_function(wrap_pyfunction!(conditional_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(transfer_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(local_transfer_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(learn, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce_json, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
