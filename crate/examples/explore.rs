use vibromotor::{sweep, Grid, Params, Settings};
fn main() {
    let p = Params::default();
    let grid = Grid { omega_min: 0.1, omega_max: 3.0, points: 120, log: false };
    for warm in [false, true] {
        let s = Settings { warm_start: warm, ..Settings::default() };
        let t = std::time::Instant::now();
        let r = sweep(&p, &grid, &s).unwrap();
        let el = t.elapsed();
        let hist: Vec<u32> = r.periods.clone();
        println!("warm={warm} steps={} time={:?} periods={:?}", r.steps, el, &hist);
    }
}
