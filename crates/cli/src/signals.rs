//! SIGINT and SIGTERM for the commands that write (reproduce, report, replay, study, sweep,
//! merge): nothing partial is left and the exit code names the signal (130 for SIGINT, 143
//! for SIGTERM, as a shell reports a process killed by it).
//!
//! [`install`] blocks both signals in every thread and has one thread wait for them
//! (`sigwait`), so no code runs in a signal handler. By default a signal removes the staging
//! directories of the process ([`remove_active_staging`], which waits for a commit in
//! progress to finish) and exits at once: the target is as it was before the command, or the
//! new result is wholly in place. While a study's or sweep's trials run ([`defer`]), a signal
//! only asks the run to stop after the block in progress (its journal stays resumable); the
//! command then calls [`exit_if_received`].

use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};

use anyhow::{Context, Result};
use entrobot_lab::results::remove_active_staging;
use nix::sys::signal::{SigSet, Signal};

/// The first signal received (its number), 0 while none.
static RECEIVED: AtomicI32 = AtomicI32::new(0);
/// Set while a run stops by itself on a signal (the study's block loop) instead of exiting.
static DEFERRED: AtomicBool = AtomicBool::new(false);
/// Set by the signal thread when a signal arrives: the stop flag of a study's run.
pub(crate) static STOP: AtomicBool = AtomicBool::new(false);
/// Set by the first caller of [`exit_now`].
static EXITING: AtomicBool = AtomicBool::new(false);

/// Blocks SIGINT and SIGTERM and starts the thread that handles them. Call it before any
/// other thread starts (threads inherit the blocked set; a thread that did not block them
/// would be killed by them instead).
pub(crate) fn install() -> Result<()> {
    let mut set = SigSet::empty();
    set.add(Signal::SIGINT);
    set.add(Signal::SIGTERM);
    set.thread_block()
        .context("cannot block SIGINT and SIGTERM")?;
    std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            loop {
                let Ok(signal) = set.wait() else { continue };
                let _ =
                    RECEIVED.compare_exchange(0, signal as i32, Ordering::SeqCst, Ordering::SeqCst);
                STOP.store(true, Ordering::SeqCst);
                if !DEFERRED.load(Ordering::SeqCst) {
                    exit_now();
                }
            }
        })
        .context("cannot start the signal thread")?;
    Ok(())
}

/// From now on a signal sets [`STOP`] only (a study's trials stop after their block).
pub(crate) fn defer() {
    DEFERRED.store(true, Ordering::SeqCst);
}

/// Ends [`defer`]: a signal received before, or any later, exits (after removing the staging
/// directories). `before_exit` runs first when a signal was received (a message saying how
/// to resume).
pub(crate) fn exit_if_received(before_exit: impl FnOnce()) {
    DEFERRED.store(false, Ordering::SeqCst);
    if RECEIVED.load(Ordering::SeqCst) != 0 {
        before_exit();
        exit_now();
    }
}

/// The exit code of a process ended by the received signal: 128 + its number.
pub(crate) fn exit_code() -> i32 {
    128 + RECEIVED.load(Ordering::SeqCst)
}

/// Removes every staging directory of the process and exits with [`exit_code`]; a second
/// caller (the signal thread and the main thread at once) waits for the first to exit.
fn exit_now() -> ! {
    if EXITING.swap(true, Ordering::SeqCst) {
        loop {
            std::thread::park();
        }
    }
    remove_active_staging();
    std::process::exit(exit_code())
}
