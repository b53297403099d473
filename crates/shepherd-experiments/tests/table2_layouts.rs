//! The committed Table 2 obstacle layouts are what the generator (`layout::generate`, printed
//! by `examples/table2_layouts.rs`) produces, and satisfy its rules.

use shepherd_experiments::layout::{
    check_layout, generate, min_gap, on_route, LayoutSpec, OPENING, TABLE2_LAYOUT_SPECS,
};
use shepherd_experiments::scenario::builtin::{table2, TABLE2_LAYOUTS};
use shepherd_flock::{Circle, Vec2};

#[test]
fn committed_layouts_are_the_generators_output() {
    assert_eq!(TABLE2_LAYOUTS.len(), TABLE2_LAYOUT_SPECS.len());
    for spec in &TABLE2_LAYOUT_SPECS {
        let s = table2(spec.name).unwrap();
        assert_eq!(s.obstacles, generate(spec), "{}", spec.name);
    }
}

#[test]
fn committed_layouts_satisfy_the_rules() {
    for spec in &TABLE2_LAYOUT_SPECS {
        let s = table2(spec.name).unwrap();
        check_layout(&s.obstacles, spec).unwrap_or_else(|e| panic!("{}: {e}", spec.name));
        assert!(on_route(&s.obstacles) >= spec.on_route.max(1));
        assert!(s
            .obstacles
            .iter()
            .all(|o| o.center.length() >= 15.0 + min_gap() + o.radius));
    }
    // The 6-obstacle layouts: 2 R + 10; 13 large: the documented 2 R + 1, edge overlap.
    assert!((TABLE2_LAYOUT_SPECS[0].gap() - min_gap() - OPENING).abs() < 1e-12);
    assert!((TABLE2_LAYOUT_SPECS[1].gap() - min_gap() - OPENING).abs() < 1e-12);
    assert!((TABLE2_LAYOUT_SPECS[2].gap() - min_gap() - 1.0).abs() < 1e-12);
    assert!(TABLE2_LAYOUT_SPECS[2].edge_overlap && !TABLE2_LAYOUT_SPECS[0].edge_overlap);
}

#[test]
fn the_rules_reject_what_they_should() {
    let spec: &LayoutSpec = &TABLE2_LAYOUT_SPECS[1];
    let ok = table2(spec.name).unwrap().obstacles;
    let mut inside_spawn = ok.clone();
    inside_spawn[5] = Circle::new(Vec2::new(80.0, 80.0), 10.0);
    assert!(check_layout(&inside_spawn, spec).is_err());
    let mut at_goal = ok.clone();
    at_goal[5] = Circle::new(Vec2::new(10.0, 10.0), 10.0);
    assert!(check_layout(&at_goal, spec).is_err());
    let mut narrow = ok.clone();
    narrow[5] = Circle::new(ok[0].center + Vec2::new(65.0, 0.0), 10.0);
    assert!(check_layout(&narrow, spec).unwrap_err().contains("gap"));
    let small = &TABLE2_LAYOUT_SPECS[0];
    let off_route: Vec<Circle> = [
        (195.0, 5.0),
        (195.0, 65.0),
        (195.0, 125.0),
        (195.0, 185.0),
        (135.0, 35.0),
        (135.0, 155.0),
    ]
    .iter()
    .map(|&(x, y)| Circle::new(Vec2::new(x, y), 5.0))
    .collect();
    assert!(check_layout(&off_route, small)
        .unwrap_err()
        .contains("route"));
}
