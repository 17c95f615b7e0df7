//! What a signal handler's [`remove_active_staging`] leaves while another thread is staging
//! files: nothing. A test binary of its own, because the removal holds the staging lock until
//! the process exits (no transaction may start or create a file after it).

use std::path::Path;
use std::time::Duration;

use entrobot_lab::results::{Transaction, remove_active_staging};

/// The staging directories in `dir`.
fn staging_in(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("entrobot-staging-"))
        .collect()
}

/// A writer starts transactions and stages files in new sub-directories as fast as it can
/// (as `reproduce` does while it writes its CSVs and figures) while the removal runs: a
/// staging directory created but not yet registered, or a file or directory created while
/// the removal walks the directory, was left behind (`interrupts::reproduce_and_report_…`
/// saw it now and then).
#[test]
fn nothing_staged_survives_the_removal() {
    let tmp = tempfile::tempdir().unwrap();
    let parent = tmp.path().to_path_buf();
    let writer = std::thread::spawn(move || {
        for i in 0u64.. {
            let Ok(mut t) = Transaction::whole(&parent.join(format!("out{i}")), false) else {
                return;
            };
            for k in 0..20 {
                if t.bytes(format!("d{k}/f.csv"), b"x\n").is_err() {
                    return;
                }
            }
            // Dropped uncommitted every other time, committed otherwise.
            if i % 2 == 0 && t.commit().is_err() {
                return;
            }
        }
    });
    std::thread::sleep(Duration::from_millis(150));
    remove_active_staging();
    // Whatever the writer does now, it creates no staging entry.
    std::thread::sleep(Duration::from_millis(100));
    assert_eq!(staging_in(tmp.path()), Vec::<String>::new());
    assert!(!writer.is_finished() || writer.join().is_ok());
}
