//! Timings of the benchmark figures on a byte series, for `benches/compare_pyinform.sh`.
//!
//! Usage: `cargo run --release -p entrobot-info --example compare -- X.u8 [REPS]`
//! (`X.u8`: one symbol per byte). `y[0] = x[0]`, `y[t] = min(x[t], x[t−1])` is derived here.
//! Prints one line per figure: `name<TAB>median_ms<TAB>value(s)`; values use 17 significant
//! digits, block entropies are comma separated. Times are wall-clock medians after one warm-up;
//! the minimum and median also go to stderr (on a shared machine the minimum is the steadier
//! figure).

use std::time::Instant;

use entrobot_info as info;

fn median_ms<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut wall = Vec::with_capacity(reps);
    let mut out = f(); // warm-up
    for _ in 0..reps {
        let t = Instant::now();
        out = f();
        wall.push(t.elapsed().as_secs_f64() * 1e3);
    }
    wall.sort_by(f64::total_cmp);
    eprintln!(
        "  wall min {:.3} ms, median {:.3} ms",
        wall[0],
        wall[reps / 2]
    );
    (wall[reps / 2], out)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: compare X.u8 [REPS]")?;
    let reps: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(11);
    let x = std::fs::read(&path)?;
    let mut y = x.clone();
    for t in 1..x.len() {
        y[t] = x[t].min(x[t - 1]);
    }
    let (ms, v) = median_ms(reps, || info::measures::entropy(&x));
    println!("plugin_H\t{ms:.3}\t{:.17e}", v?);
    let (ms, v) = median_ms(reps, || info::block_entropies(&x, 8));
    let v: Vec<String> = v?.iter().map(|h| format!("{h:.17e}")).collect();
    println!("block_H_1..8\t{ms:.3}\t{}", v.join(","));
    let (ms, v) = median_ms(reps, || info::active_information(&x, 3));
    println!("AIS_k3\t{ms:.3}\t{:.17e}", v?);
    let (ms, v) = median_ms(reps, || info::mutual_information(&x, &y));
    println!("MI_xy\t{ms:.3}\t{:.17e}", v?);
    let (ms, v) = median_ms(reps, || info::transfer_entropy(&x, &y, 1));
    println!("TE_x_to_y_k1\t{ms:.3}\t{:.17e}", v?);
    Ok(())
}
