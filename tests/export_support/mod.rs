//! Hulls built in code for the export tests (independent of the hull file layer).

#![allow(dead_code)] // each test crate uses its own part

use hullfit::hull::{Design, Hull, Station, Units};

/// The Wigley hull y = (B/2)(1 − (2ξ/L)²)(1 − (d/T)²), ξ = x − L/2, d = T − z, with
/// `stations` stations and `waterlines` offsets each, expressed in `units`.
pub fn wigley(stations: usize, waterlines: usize, units: Units) -> Hull {
    let k = 1.0 / units.metres();
    let (l, b, t) = (100.0, 10.0, 6.25);
    let mut hull = Hull {
        name: String::from("Wigley hull"),
        units,
        design: Design {
            lpp: Some(l * k),
            beam: Some(b * k),
            draft: Some(t * k),
            depth: None,
            density: Some(1.025),
        },
        ..Hull::default()
    };
    for i in 0..stations {
        let x = l * i as f64 / (stations - 1) as f64;
        let xi = 2.0 * (x - 0.5 * l) / l;
        let half = 0.5 * b * (1.0 - xi * xi);
        let points = (0..waterlines)
            .map(|j| {
                let z = t * j as f64 / (waterlines - 1) as f64;
                let d = (t - z) / t;
                [half * (1.0 - d * d) * k, z * k]
            })
            .collect();
        let mut st = Station::new(x * k, points);
        st.name = Some(format!("ST{i}"));
        hull.stations.push(st);
    }
    hull
}
