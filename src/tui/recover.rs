//! Reading the autosave (recovery) file back.
//!
//! The autosave holds work in progress, which may not pass the hull file's checks yet (a
//! station with one point, a girth that zig-zags while a column is being retyped), so it is
//! read without them: this reader takes the text [`crate::hull::to_toml_string`] writes and
//! builds the hull as it was, valid or not.

use serde::Deserialize;

use crate::hull::{Design, FitOverrides, Hull, Station, Units};
use crate::spline::fit::{ControlPoints, KnotKind, Parameterization};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileText {
    name: Option<String>,
    units: Option<String>,
    design: Option<DesignText>,
    fit: Option<FitText>,
    #[serde(default)]
    stations: Vec<StationText>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DesignText {
    lpp: Option<f64>,
    beam: Option<f64>,
    draft: Option<f64>,
    depth: Option<f64>,
    density: Option<f64>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum CountText {
    Count(usize),
    Word(String),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FitText {
    degree: Option<usize>,
    control_points: Option<CountText>,
    tolerance: Option<f64>,
    smoothing: Option<f64>,
    parameterization: Option<String>,
    knots: Option<String>,
    reparam_iterations: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StationText {
    name: Option<String>,
    x: f64,
    #[serde(default)]
    points: Vec<[f64; 2]>,
    #[serde(default)]
    knuckles: Vec<usize>,
    fit: Option<FitText>,
    control: Option<Vec<[f64; 2]>>,
    control_pieces: Option<Vec<usize>>,
}

fn fit(text: Option<FitText>) -> Result<FitOverrides, String> {
    let Some(f) = text else {
        return Ok(FitOverrides::default());
    };
    let control_points = match f.control_points {
        None => None,
        Some(CountText::Count(n)) => Some(ControlPoints::Count(n)),
        Some(CountText::Word(w)) if w == "auto" => Some(ControlPoints::Auto),
        Some(CountText::Word(w)) => return Err(format!("control_points = \"{w}\"")),
    };
    let parameterization = f
        .parameterization
        .map(|p| Parameterization::parse(&p).ok_or(format!("parameterization = \"{p}\"")))
        .transpose()?;
    let knots = f
        .knots
        .map(|k| KnotKind::parse(&k).ok_or(format!("knots = \"{k}\"")))
        .transpose()?;
    Ok(FitOverrides {
        degree: f.degree,
        control_points,
        tolerance: f.tolerance,
        smoothing: f.smoothing,
        parameterization,
        knots,
        reparam_iterations: f.reparam_iterations,
    })
}

/// The hull an autosave describes, without the checks of a hull file.
pub fn read_recovery(text: &str) -> Result<Hull, String> {
    let file: FileText = toml::from_str(text).map_err(|e| e.message().to_string())?;
    let units = match file.units {
        None => Units::default(),
        Some(u) => Units::parse(&u).ok_or(format!("units = \"{u}\""))?,
    };
    let design = file.design.map_or_else(Design::default, |d| Design {
        lpp: d.lpp,
        beam: d.beam,
        draft: d.draft,
        depth: d.depth,
        density: d.density,
    });
    let stations = file
        .stations
        .into_iter()
        .map(|s| {
            Ok(Station {
                name: s.name,
                x: s.x,
                points: s.points,
                knuckles: s.knuckles,
                fit: fit(s.fit)?,
                control: s.control,
                control_pieces: s.control_pieces,
            })
        })
        .collect::<Result<_, String>>()?;
    Ok(Hull {
        name: file
            .name
            .unwrap_or_else(|| crate::hull::DEFAULT_HULL_NAME.to_string()),
        units,
        design,
        fit: fit(file.fit)?,
        stations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::to_toml_string;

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
