//! Reading a results directory: the report reads `entrobot reproduce`'s files with the lab's
//! one schema ([`entrobot_lab::results::reproduce`]), which defines, writes and reads every
//! file; nothing is re-declared here.

pub use entrobot_lab::results::ReproduceDir as Results;
pub use entrobot_lab::results::reproduce::{
    MeasureSummary, Move, PolicyRow, ReproduceManifest as Manifest, SummaryRow,
};
pub use entrobot_lab::results::{ReadError, ReadProblem};
