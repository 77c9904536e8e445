use vibromotor::{characteristics, Model, Params, Settings};
fn main() {
    let p = Params::default();
    for model in [Model::Penalty, Model::Clutch] {
        for &omega in &[0.05, 0.1, 0.5, 1.0, 3.0, 5.0] {
            let s = Settings {
                model,
                ..Settings::default()
            };
            let t = std::time::Instant::now();
            let c = characteristics(&p, omega, &s).unwrap();
            let el = t.elapsed();
            let sp = Settings {
                model,
                accelerate: false,
                ..Settings::default()
            };
            let d = characteristics(&p, omega, &sp).unwrap();
            println!("{model:?} w={omega} v2={:.8e} av={:.8e} eta={:.8e} res={:.1e} periods={} conv={} | plain periods={} dv2={:.1e} deta={:.1e} {:?}",
                c.mean_v2, c.a_v, c.eta, c.energy_residual, c.periods, c.converged, d.periods, d.mean_v2/c.mean_v2-1.0, d.eta/c.eta-1.0, el);
        }
    }
}
