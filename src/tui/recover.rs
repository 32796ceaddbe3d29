//! Reading the autosave (recovery) file back.
//!
//! The autosave holds work in progress, which may not pass the hull file's checks yet (a
//! station with one point, a girth that zig-zags while a column is being retyped), so it is
//! read without them ([`crate::hull::parse_hull_unchecked`]): the text
//! [`crate::hull::to_toml_string`] writes comes back as the hull it was, valid or not.

use crate::hull::{Hull, parse_hull_unchecked};

/// The hull an autosave describes, without the checks of a hull file.
pub fn read_recovery(text: &str) -> Result<Hull, String> {
    parse_hull_unchecked(text, "the recovery file").map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::{Design, FitOverrides, Station, Units, to_toml_string};
    use crate::spline::fit::{ControlPoints, KnotKind, Parameterization};

    #[test]
    fn work_in_progress_reads_back_exactly() {
        let mut a = Station::new(0.0, vec![[0.0, 0.0], [1.5, 0.25], [0.5, 0.5], [2.0, 3.0]]);
        a.knuckles = vec![1];
        a.fit.control_points = Some(ControlPoints::Count(7));
        a.fit.parameterization = Some(Parameterization::Chord);
        a.control = Some(vec![[0.0, 0.0], [1.0, 1.0], [1.2, 1.5], [2.0, 3.0]]);
        a.control_pieces = Some(vec![2, 2]);
        let b = Station {
            name: Some("bow \"x\"".into()),
            ..Station::new(10.0, vec![[0.1, 0.2]])
        };
        let hull = Hull {
            name: "work".into(),
            units: Units::Millimetre,
            design: Design {
                draft: Some(6.25),
                ..Design::default()
            },
            fit: FitOverrides {
                smoothing: Some(1e-3),
                control_points: Some(ControlPoints::Auto),
                knots: Some(KnotKind::Clamped),
                ..FitOverrides::default()
            },
            stations: vec![a, b],
        };
        assert!(
            crate::hull::validate(&hull, "x").is_err(),
            "the hull is not valid"
        );
        let back = read_recovery(&to_toml_string(&hull)).expect("reads");
        assert_eq!(back, hull);
    }

    #[test]
    fn garbage_is_an_error() {
        assert!(read_recovery("name = ").is_err());
        assert!(read_recovery("units = \"cubits\"").is_err());
        assert!(read_recovery("[[stations]]\nx = 1.0\nfit = { knots = \"wavy\" }").is_err());
    }
}
