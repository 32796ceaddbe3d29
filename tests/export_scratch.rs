#[path = "export_support/mod.rs"]
mod support;
use hullfit::export::*;
use hullfit::fitted::FittedHull;
#[test]
fn scratch() {
    let hull = support::wigley(21, 11, hullfit::hull::Units::Metre);
    let fitted = FittedHull::new(&hull);
    let t = std::time::Instant::now();
    let svg = body_plan_svg(&hull, &fitted, &BodyPlanOptions::default()).unwrap();
    eprintln!("svg {:?} {} bytes", t.elapsed(), svg.len());
    std::fs::write("/tmp/bp.svg", &svg).unwrap();
    let svg = body_plan_svg(&hull, &fitted, &BodyPlanOptions{points:true, control:true, ..Default::default()}).unwrap();
    std::fs::write("/tmp/bp2.svg", &svg).unwrap();
    let t = std::time::Instant::now();
    let d = body_plan_dxf(&hull, &fitted, &BodyPlanOptions::default()).unwrap();
    eprintln!("dxf {:?} {} bytes", t.elapsed(), d.len());
    std::fs::write("/tmp/bp.dxf", &d).unwrap();
}
