//! The lane kernel's tallied runs on the calling thread, with lanes set up once per thread
//! and world: a study evaluates every trial's policies this way (its trials run in parallel,
//! so a trial's runs need no threads of their own).

use std::cell::RefCell;

use entrobot_sim::lanes::{LaneRun, LaneTallier};
use entrobot_sim::{RobotWorld, SensorState, WorldParams};

use crate::measures::{RunCounts, RunMeasures};

thread_local! {
    /// This thread's lanes and the world parameters they were set up for.
    static TALLIER: RefCell<Option<(WorldParams, LaneTallier)>> = const { RefCell::new(None) };
}

/// Runs every run of `runs` (`moves` moves each) in the world of `params` (valid) through
/// the lane kernel on this thread, and calls `each(i, measures, state counts)` for run `i` of `runs`, in order: the
/// measures and counts [`RunCounts::tally_measures`] gives, bit for bit those of the runs
/// pushed move by move.
pub(crate) fn tally_here(
    params: &WorldParams,
    runs: &[LaneRun<'_>],
    moves: u64,
    mut each: impl FnMut(usize, RunMeasures, [u64; SensorState::COUNT]),
) {
    TALLIER.with(|cell| {
        let mut cached = cell.borrow_mut();
        let fresh = match &*cached {
            Some((kept, _)) => !same_bits(kept, params),
            None => true,
        };
        if fresh {
            let world = RobotWorld::new(params).expect("the configuration was validated");
            *cached = Some((params.clone(), LaneTallier::new(&world)));
        }
        let (_, tallier) = cached.as_mut().expect("set up above");
        tallier.run(runs, moves, RunCounts::tally_bin, |i, t| {
            let (m, states) = RunCounts::tally_measures(t);
            each(i, m, states);
        });
    });
}

/// Whether two world parameter sets are the same bit for bit (so that lanes set up for one
/// are those of the other: `==` would take `-0.0` for `0.0`). Every field is named, so a new
/// one fails to compile here until it is compared.
fn same_bits(a: &WorldParams, b: &WorldParams) -> bool {
    let WorldParams {
        arena_width,
        arena_height,
        robot_width,
        max_forward,
        edge_margin,
        forward_noise_max,
        turn_noise_max,
        sensor_inset,
        forward_stop,
        start_x,
        start_y,
        start_heading,
    } = a;
    let bits = |x: &f64, y: f64| x.to_bits() == y.to_bits();
    let opt = |x: &Option<f64>, y: Option<f64>| x.map(f64::to_bits) == y.map(f64::to_bits);
    bits(arena_width, b.arena_width)
        && bits(arena_height, b.arena_height)
        && bits(robot_width, b.robot_width)
        && bits(max_forward, b.max_forward)
        && bits(edge_margin, b.edge_margin)
        && bits(forward_noise_max, b.forward_noise_max)
        && bits(turn_noise_max, b.turn_noise_max)
        && bits(sensor_inset, b.sensor_inset)
        && *forward_stop == b.forward_stop
        && opt(start_x, b.start_x)
        && opt(start_y, b.start_y)
        && bits(start_heading, b.start_heading)
}
