//! What the command prints: records of characteristics, histories and maps, as JSON or CSV with
//! every number at full precision, in the paper's units or SI.

use std::fmt::Write as _;

use vibromotor::{Characteristics, History, Map, Performance};

use super::system::Units;

/// Output formats.
#[derive(Clone, Copy, clap::ValueEnum, PartialEq, Eq)]
pub enum Format {
    Json,
    Csv,
}

const PAPER_FIELDS: [&str; 10] = [
    "omega",
    "mean_v2",
    "a_n",
    "a_v",
    "eta",
    "periods",
    "steps",
    "converged",
    "energy_residual",
    "dt_exceeds_chatter_bound",
];

const SI_FIELDS: [&str; 10] = [
    "freq_hz",
    "speed_m_s",
    "useful_work_j",
    "power_w",
    "input_power_w",
    "eta",
    "periods",
    "steps",
    "converged",
    "energy_residual",
];

/// Warns on stderr of records whose numbers may mislead: a dt over the chatter bound, or no
/// steady state.
fn warn(records: &[Characteristics]) {
    for c in records {
        if c.dt_exceeds_chatter_bound {
            eprintln!(
                "vibromotor: warning: at omega = {}, dt = {} exceeds the chatter bound 2/(lambda(1+1/mu)+h1+h2/mu) = {}; \
                 the coupling may chatter (omit --dt for an automatic step)",
                c.omega, c.dt, c.chatter_bound
            );
        }
        if !c.converged {
            eprintln!(
                "vibromotor: warning: at omega = {}, no steady state after {} periods (change {:e})",
                c.omega, c.periods, c.change
            );
        }
    }
}

/// One record per ω: in the paper's units every field of [`Characteristics`] (JSON, NaN as
/// null) or the main ones (CSV); in SI the drive's performance.
pub fn records(records: &[Characteristics], units: Units, m1: f64, format: Format) -> String {
    warn(records);
    if units == Units::Si {
        let rows: Vec<(Performance, &Characteristics)> = records
            .iter()
            .map(|c| {
                (
                    Performance::new(c.omega, c.mean_v2, c.a_n, c.a_v, c.eta, m1),
                    c,
                )
            })
            .collect();
        if format == Format::Json {
            let list: Vec<serde_json::Value> = rows
                .iter()
                .map(|(p, c)| {
                    let mut v = serde_json::to_value(p).unwrap_or_default();
                    v["periods"] = c.periods.into();
                    v["steps"] = c.steps.into();
                    v["converged"] = c.converged.into();
                    v["energy_residual"] = serde_json::json!(c.energy_residual);
                    v
                })
                .collect();
            return serde_json::to_string_pretty(&list).unwrap_or_default();
        }
        let mut out = SI_FIELDS.join(",");
        for (p, c) in rows {
            let [f, speed, work, power, input_power, eta] = p.values();
            let _ = write!(
                out,
                "\n{f:?},{speed:?},{work:?},{power:?},{input_power:?},{eta:?},{},{},{},{:?}",
                c.periods, c.steps, c.converged, c.energy_residual
            );
        }
        return out;
    }
    if format == Format::Json {
        return serde_json::to_string_pretty(records).unwrap_or_default();
    }
    let mut out = PAPER_FIELDS.join(",");
    for c in records {
        let _ = write!(
            out,
            "\n{:?},{:?},{:?},{:?},{:?},{},{},{},{:?},{}",
            c.omega,
            c.mean_v2,
            c.a_n,
            c.a_v,
            c.eta,
            c.periods,
            c.steps,
            c.converged,
            c.energy_residual,
            c.dt_exceeds_chatter_bound
        );
    }
    out
}

/// A time history (t in s, lengths in m and velocities in m/s in SI: the same numbers).
pub fn history(h: &History, format: Format) -> String {
    if format == Format::Json {
        return serde_json::to_string(h).unwrap_or_default();
    }
    let mut out = String::from("t,u1,u2,v1,v2,v1_minus_v2,engaged");
    for i in 0..h.len() {
        let _ = write!(
            out,
            "\n{:?},{:?},{:?},{:?},{:?},{:?},{}",
            h.t[i],
            h.u1[i],
            h.u2[i],
            h.v1[i],
            h.v2[i],
            h.v1[i] - h.v2[i],
            u8::from(h.engaged[i])
        );
    }
    out
}

/// A map: CSV columns the two axes (named and valued as given) then the characteristics,
/// row-major; in SI the performance.
pub fn map(
    map: &Map,
    (x_name, y_name): (&str, &str),
    (x, y): (&[f64], &[f64]),
    units: Units,
    m1: f64,
    omegas: &dyn Fn(usize) -> f64,
    format: Format,
) -> String {
    let unsteady = map.converged.iter().filter(|&&c| !c).count();
    if unsteady > 0 {
        eprintln!(
            "vibromotor: warning: {unsteady} of {} cells reached no steady state",
            map.converged.len()
        );
    }
    if format == Format::Json {
        let doc = serde_json::json!({ "x": { "name": x_name, "values": x }, "y": { "name": y_name, "values": y }, "units": if units == Units::Si { "si" } else { "paper" }, "map": map });
        return serde_json::to_string(&doc).unwrap_or_default();
    }
    let fields = match units {
        Units::Paper => "mean_v2,a_n,a_v,eta,energy_residual,periods,converged",
        Units::Si => {
            "speed_m_s,useful_work_j,power_w,input_power_w,eta,energy_residual,periods,converged"
        }
    };
    let mut out = format!("{x_name},{y_name},{fields}");
    let nx = x.len();
    for (j, yv) in y.iter().enumerate() {
        for (i, xv) in x.iter().enumerate() {
            let k = j * nx + i;
            let tail = format!(
                "{:?},{},{}",
                map.energy_residual[k], map.periods[k], map.converged[k]
            );
            let _ = match units {
                Units::Paper => write!(
                    out,
                    "\n{xv:?},{yv:?},{:?},{:?},{:?},{:?},{tail}",
                    map.mean_v2[k], map.a_n[k], map.a_v[k], map.eta[k]
                ),
                Units::Si => {
                    let p = Performance::new(
                        omegas(k),
                        map.mean_v2[k],
                        map.a_n[k],
                        map.a_v[k],
                        map.eta[k],
                        m1,
                    );
                    write!(
                        out,
                        "\n{xv:?},{yv:?},{:?},{:?},{:?},{:?},{:?},{tail}",
                        p.speed_m_s, p.useful_work_j, p.power_w, p.input_power_w, p.eta
                    )
                }
            };
        }
    }
    out
}
