//! Golden values: the first moves of the seeded default trial and its policy history. A
//! change here changes every published number: make it only on purpose, and say so in the
//! changelog.

use entrobot_sim::{
    LearningParams, PaperLearner, RobotWorld, StreamKind, StreamPath, UpdateRule, WorldParams,
    run_learning_trial, stream, stream_seed,
};

#[test]
fn first_moves_of_seed_1() {
    let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
    let mut learner = PaperLearner::new(16, 5, UpdateRule::EveryMove);
    let path = StreamPath::Learning { trial: 0 };
    let mut agent = stream(1, StreamKind::Agent, path);
    let trial = run_learning_trial(
        &mut world,
        &mut learner,
        &LearningParams::default(),
        stream_seed(1, StreamKind::World, path),
        &mut agent,
    );
    let got: Vec<String> = trial.steps[..12]
        .iter()
        .map(|s| format!("{} {} {} {:.12}", s.t, s.state, s.action, s.reward))
        .collect();
    let golden = [
        "0 0 2 0.000000000000",
        "1 0 1 0.000000000000",
        "2 0 0 4.533462131903",
        "3 3 2 0.000000000000",
        "4 5 0 0.000000000000",
        "5 5 2 2.000000000000",
        "6 12 0 9.050603459289",
        "7 3 2 0.000000000000",
        "8 5 2 2.000000000000",
        "9 12 0 9.021880972243",
        "10 3 0 0.000000000000",
        "11 3 4 0.000000000000",
    ];
    assert_eq!(got, golden);
    let history: Vec<(u64, u64, String)> = trial
        .history
        .records
        .iter()
        .map(|r| (r.first_move, r.moves, r.policy.robot_spec()))
        .collect();
    let expected = [
        (0, 3, "rand"),
        (3, 3, "0=F"),
        (6, 1, "0=F,5=R"),
        (7, 6, "0=F,5=R,12=F"),
        (13, 5, "0=F,3=A,5=R,12=F"),
        (18, 4, "0=F,3=A,4=F,5=R,12=F"),
        (22, 29, "0=F,2=A,3=A,4=F,5=R,12=F"),
        (51, 39, "0=F,1=R,2=A,3=A,4=F,5=R,12=F"),
        (90, 412, "0=F,1=R,2=A,3=A,4=F,5=R,8=F,12=F"),
    ];
    let expected: Vec<(u64, u64, String)> = expected
        .iter()
        .map(|&(f, t, p)| (f, t, p.to_string()))
        .collect();
    assert_eq!(history, expected);
}
