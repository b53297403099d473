//! Plan the flock's path (stage 2) among obstacles with the paper's DE, and compare it with the
//! exact shortest path from the tangent visibility graph.
//!
//! `cargo run --release --example plan_path -- [SEED]`

use shepherd::geom::{Circle, Vec2};
use shepherd::planning::{FieldBounds, PlannerConfig, Stage2Scene};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seed: u64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(42);
    let obstacles = [
        Circle::new(Vec2::new(40.0, 40.0), 10.0),
        Circle::new(Vec2::new(20.0, 60.0), 10.0),
        Circle::new(Vec2::new(60.0, 20.0), 10.0),
    ];
    let config = PlannerConfig {
        exact: true,
        ..PlannerConfig::default()
    };
    let report = Stage2Scene {
        gcm: Vec2::new(80.0, 80.0),
        goal: Vec2::ZERO,
        obstacles: &obstacles,
        flock_radius: 8.0,
        bounds: FieldBounds::square(200.0),
    }
    .plan(&config, seed)?;
    println!(
        "DE path: length {:.3}, violation {}, {} evaluations",
        report.length, report.violation, report.evaluations
    );
    for (i, w) in report.waypoints.iter().enumerate() {
        println!("  way-point {}: ({:.2}, {:.2})", i + 1, w.x, w.y);
    }
    if let Some(exact) = report.exact {
        let exact = exact?;
        println!(
            "exact optimum: {:.3}; DE / exact = {:.4}",
            exact.path.length, exact.ratio
        );
    }
    Ok(())
}
