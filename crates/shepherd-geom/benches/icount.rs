//! Instruction-count benchmarks (see docs/CONTRIBUTING.md): `icount --list` prints the names,
//! `icount NAME ITERS` sets NAME up once and runs its body ITERS times.

use std::hint::black_box;

use shepherd_geom::CubicSpline;

mod support;

const NAMES: &[&str] = &[
    "geom/sample_path_d3_p100",
    "geom/path_length_d3_p100",
    "geom/spline_new_n5",
];

fn run(name: &str, iters: u64) -> Result<(), String> {
    let mut path = support::PaperPath::new().map_err(|e| e.to_string())?;
    match name {
        "geom/sample_path_d3_p100" => {
            for _ in 0..iters {
                path.sample().map_err(|e| e.to_string())?;
            }
        }
        "geom/path_length_d3_p100" => {
            for _ in 0..iters {
                path.length().map_err(|e| e.to_string())?;
            }
        }
        "geom/spline_new_n5" => {
            let knots = path.sampler.knots().to_vec();
            let (_, ys) = path.coordinates();
            for _ in 0..iters {
                let s = CubicSpline::new(black_box(&knots), black_box(&ys))
                    .map_err(|e| e.to_string())?;
                black_box(s);
            }
        }
        _ => return Err(format!("unknown benchmark {name:?}; try --list")),
    }
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.as_slice() {
        [flag] if flag == "--list" => {
            for name in NAMES {
                println!("{name}");
            }
            Ok(())
        }
        [name, iters] => iters
            .parse::<u64>()
            .map_err(|e| format!("ITERS {iters:?}: {e}"))
            .and_then(|n| run(name, n)),
        // `cargo bench` runs every bench target with `--bench`: do nothing then.
        [flag] if flag == "--bench" => Ok(()),
        _ => Err("usage: icount --list | icount NAME ITERS".to_string()),
    };
    if let Err(e) = result {
        eprintln!("icount: {e}");
        std::process::exit(2);
    }
}
