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

/// A small hard-chine boat: 9 stations of straight V-bottoms and flared sides meeting at a
/// chine knuckle (two spline pieces each), Lpp 8 m, in `units`.
pub fn chine(units: Units) -> Hull {
    let k = 1.0 / units.metres();
    let mut hull = Hull {
        name: String::from("Chine test boat"),
        units,
        design: Design {
            lpp: Some(8.0 * k),
            beam: Some(3.6 * k),
            draft: Some(0.6 * k),
            depth: Some(1.4 * k),
            density: None,
        },
        ..Hull::default()
    };
    for i in 0..9 {
        let f = i as f64 / 8.0;
        let shape = hullfit::shapes::deadrise_chine(
            12.0 + 16.0 * f,
            1.6 - 0.5 * f * f,
            [1.8 - 0.4 * f * f, 1.2 + 0.2 * f],
        );
        let points = shape.points.iter().map(|p| [p[0] * k, p[1] * k]).collect();
        let mut st = Station::new(i as f64 * k, points);
        st.knuckles = shape.knuckles;
        hull.stations.push(st);
    }
    hull
}
