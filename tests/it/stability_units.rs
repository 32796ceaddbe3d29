//! The same hull in metres and in millimetres: the same tonnes, every length scaled, the same
//! verdict of every criterion.

use crate::stability_common;

use std::path::Path;

use hullfit::fitted::FittedHull;
use hullfit::hull::{Units, load_hull};
use hullfit::stability::{Gravity, Righting, StabilityModel, TrimMode, float, is_code_2008};

#[test]
fn millimetres_give_the_same_tonnes_and_criteria() {
    let m_hull =
        load_hull(&Path::new(env!("CARGO_MANIFEST_DIR")).join("hulls/merchant.toml")).unwrap();
    let mm_hull = stability_common::scaled(&m_hull, 1000.0, Units::Millimetre);
    let mut results = Vec::new();
    for (hull, k) in [(&m_hull, 1.0), (&mm_hull, 1000.0)] {
        let fitted = FittedHull::new(hull);
        let model = StabilityModel::new(hull, &fitted).unwrap();
        let volume = model.design.volume(12000.0);
        let g = Gravity {
            lcg: 59.0 * k,
            tcg: 0.0,
            vcg: Some(7.2 * k),
        };
        let f = float(&model, volume, &g, None).unwrap();
        let mut r = Righting::new(&model, volume, g, TrimMode::Free).unwrap();
        let gz: Vec<f64> = r
            .curve(&[10.0, 30.0, 50.0])
            .unwrap()
            .iter()
            .map(|p| p.gz / k)
            .collect();
        let a = r.analyse(&[]).unwrap();
        let c = is_code_2008(&a, hull.units.as_str(), hull.units.metres());
        results.push((f, gz, c, k));
    }
    let (m, mm) = (&results[0], &results[1]);
    let close = |a: f64, b: f64, what: &str| {
        assert!(
            (a - b).abs() <= 1e-9 * a.abs().max(1e-3),
            "{what}: {a} in m against {b} from mm"
        )
    };
    close(
        m.0.hydrostatics.displacement,
        mm.0.hydrostatics.displacement,
        "tonnes",
    );
    close(m.0.hydrostatics.tpc, mm.0.hydrostatics.tpc, "tpc");
    close(m.0.hydrostatics.mct, mm.0.hydrostatics.mct, "mct");
    close(
        m.0.hydrostatics.draft_aft,
        mm.0.hydrostatics.draft_aft / 1000.0,
        "draft aft",
    );
    close(m.0.gmt.unwrap(), mm.0.gmt.unwrap() / 1000.0, "GMt");
    for (a, b) in m.1.iter().zip(&mm.1) {
        close(*a, *b, "GZ");
    }
    for (a, b) in m.2.iter().zip(&mm.2) {
        assert_eq!(a.pass, b.pass, "{}: {a:?} against {b:?}", a.name);
        if a.unit == "deg" {
            // The maximum's heel is searched to 1e-7°, but the two hulls' fits agree only to
            // a few parts in 1e9 (the refinement and the closest points stop at relative
            // tolerances): at a flat maximum that moves the heel by up to some 1e-6°.
            assert!(
                (a.attained - b.attained).abs() < 1e-5,
                "{a:?} against {b:?}"
            );
            continue;
        }
        let k = 1000.0;
        close(a.attained, b.attained / k, a.name);
        close(a.required, b.required / k, a.name);
    }
}
