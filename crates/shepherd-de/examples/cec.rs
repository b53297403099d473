//! The CEC benchmark tables.
//!
//! `cargo run --release -p shepherd-de --example cec -- 2006 [variant] [runs]`: CEC 2006 g01–g24
//! at 500 000 evaluations (25 runs by default, as the competition requires), in the report's
//! format: best, median, worst, mean and standard deviation of f(x) − f(x*), feasibility rate and
//! success (feasible with f(x) − f(x*) ≤ 10⁻⁴) per problem.
//!
//! `… --example cec -- 2017 D [variant] [runs] [functions]`: CEC 2017 (bound-constrained) at
//! D = 10 or 30, 10 000·D evaluations, 51 runs by default; error f(x) − F*, errors below 10⁻⁸
//! taken as 0 (the competition's rule): best, worst, median, mean, std.
//!
//! `variant` is one of `jso` (default), `lshade`, `shade`, `paper`, each optionally followed by
//! `-eps` (the ε-constrained method with its defaults) or `-eps:θ,cp,tc`, and by `-g` (the
//! gradient repair, `GradientRepair::standard()`) or `-g:rate,iterations`; `-epsg` is
//! `-eps-g` (εDEg's combination, e.g. `jso-epsg`). A fourth argument
//! `2006 variant runs 6,13` restricts the problems. Runs use seeds 1…runs, one thread.
#![allow(clippy::print_stdout, clippy::cast_precision_loss)]

#[path = "../suites/cec2006.rs"]
mod cec2006;
#[path = "../suites/cec2017.rs"]
mod cec2017;

use shepherd_de::{ConstraintHandling, De, GradientRepair, ParameterControl, Problem, Strategy};

fn config(variant: &str, evaluations: usize) -> De {
    let b = De::builder().max_evaluations(evaluations);
    // `name[-eps[:θ,cp,tc]][-g[:rate,iterations]]`, and `name-epsg` for `name-eps-g`.
    let variant = variant.replace("-epsg", "-eps-g");
    let mut parts = variant.split('-');
    let name = parts.next().expect("a variant name");
    let numbers =
        |p: &str| -> Vec<f64> { p.split(',').map(|x| x.parse().expect("number")).collect() };
    let (mut eps, mut repair) = (None, None);
    for flag in parts {
        let (flag, params) = match flag.split_once(':') {
            Some((f, p)) => (f, Some(numbers(p))),
            None => (flag, None),
        };
        match (flag, params) {
            ("eps", None) => eps = Some(ConstraintHandling::epsilon()),
            ("eps", Some(v)) => {
                eps = Some(ConstraintHandling::Epsilon {
                    theta: v[0],
                    cp: v[1],
                    tc: v[2],
                });
            }
            ("g", None) => repair = Some(GradientRepair::standard()),
            ("g", Some(v)) => {
                repair = Some(GradientRepair {
                    rate: v[0],
                    iterations: v[1] as usize,
                });
            }
            (other, _) => panic!("unknown option -{other}"),
        }
    }
    let b = match name {
        "jso" => b.jso(),
        "lshade" => b.lshade(),
        "shade" => b
            .population(100)
            .strategy(Strategy::CurrentToPBestArchive { p: 0.1 })
            .control(ParameterControl::shade()),
        "paper" => b,
        other => panic!("unknown variant {other}"),
    };
    let b = match eps {
        Some(h) => b.constraint_handling(h),
        None => b,
    };
    let b = match repair {
        Some(r) => b.gradient_repair(r),
        None => b,
    };
    b.build().expect("valid settings")
}

struct Stats {
    best: f64,
    median: f64,
    worst: f64,
    mean: f64,
    std: f64,
}

fn stats(v: &mut [f64]) -> Stats {
    v.sort_by(f64::total_cmp);
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    Stats {
        best: v[0],
        median: v[v.len() / 2],
        worst: v[v.len() - 1],
        mean,
        std: var.sqrt(),
    }
}

fn run_2006(variant: &str, runs: u64, only: Option<&str>) {
    let de = config(variant, 500_000);
    println!("CEC 2006, {variant}, 500 000 evaluations, {runs} runs (seeds 1…{runs})");
    println!("| problem | f* | best | median | worst | mean | std | feasible | success (≤ 1e-4) |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let (mut all_feasible, mut solved, mut solved_once) = (0, 0, 0);
    let mut notes = Vec::new();
    let ids: Vec<usize> = match only {
        Some(list) => list
            .split(',')
            .map(|g| g.parse().expect("problem id"))
            .collect(),
        None => (1..=24).collect(),
    };
    for &id in &ids {
        let g = cec2006::G(id);
        let mut errors = Vec::new();
        let (mut feasible, mut success) = (0, 0);
        let mut violations = Vec::new();
        for seed in 1..=runs {
            let s = de.solve(&g, seed).expect("infallible");
            if !s.is_feasible() {
                violations.push(s.violation);
            }
            let e = s.objective - g.optimum();
            if s.is_feasible() {
                feasible += 1;
                if e <= 1e-4 {
                    success += 1;
                }
            }
            errors.push(if s.is_feasible() { e } else { f64::INFINITY });
        }
        let st = stats(&mut errors);
        if !violations.is_empty() {
            let v = stats(&mut violations);
            notes.push(format!(
                "g{id:02}: {} infeasible runs, violation of their best: min {:.3e}, median {:.3e}, max {:.3e}",
                violations.len(),
                v.best,
                v.median,
                v.worst
            ));
        }
        if feasible == runs {
            all_feasible += 1;
        }
        if success == runs {
            solved += 1;
        }
        if success > 0 {
            solved_once += 1;
        }
        println!(
            "| g{id:02} | {:.10} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {feasible}/{runs} | {success}/{runs} |",
            g.optimum(),
            st.best,
            st.median,
            st.worst,
            st.mean,
            st.std
        );
    }
    println!(
        "\nfeasible in every run: {all_feasible}/24; within 1e-4 of f* in every run: {solved}/24, \
         in at least one run: {solved_once}/24 (errors of infeasible runs shown as inf)"
    );
    for n in notes {
        println!("{n}");
    }
}

fn run_2017(d: usize, variant: &str, runs: u64, functions: &[usize]) {
    let budget = 10_000 * d;
    let de = config(variant, budget);
    println!("CEC 2017, D = {d}, {variant}, {budget} evaluations, {runs} runs (seeds 1…{runs})");
    println!("| F | best | worst | median | mean | std |");
    println!("|---|---|---|---|---|---|");
    for &f in functions {
        let p = cec2017::Function::new(f, d).expect("data for D = 10 and 30");
        let mut errors = Vec::new();
        for seed in 1..=runs {
            let s = de.solve(&p, seed).expect("infallible");
            let e = s.objective - p.optimum();
            errors.push(if e < 1e-8 { 0.0 } else { e });
        }
        let st = stats(&mut errors);
        println!(
            "| F{f} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} |",
            st.best, st.worst, st.median, st.mean, st.std
        );
        let _ = p.dimension();
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize| args.get(i).map(String::as_str);
    match arg(0) {
        Some("2006") => {
            let variant = arg(1).unwrap_or("jso");
            let runs = arg(2).map_or(25, |r| r.parse().expect("runs"));
            run_2006(variant, runs, arg(3));
        }
        Some("2017") => {
            let d = arg(1).map_or(10, |d| d.parse().expect("D"));
            let variant = arg(2).unwrap_or("jso");
            let runs = arg(3).map_or(51, |r| r.parse().expect("runs"));
            let functions: Vec<usize> = match arg(4) {
                Some(list) => list.split(',').map(|f| f.parse().expect("F")).collect(),
                None => cec2017::FUNCTIONS.to_vec(),
            };
            run_2017(d, variant, runs, &functions);
        }
        Some("values") => {
            // F(x) at the two points of the reference-value test (tests/cec2017.rs).
            for d in [10, 30] {
                for f in cec2017::FUNCTIONS {
                    let p = cec2017::Function::new(f, d).expect("data");
                    let (p1, p2) = cec2017::test_points(&p);
                    println!("({d}, {f}, {:?}, {:?}),", p.value(&p1), p.value(&p2));
                }
            }
        }
        _ => {
            println!(
                "usage: cec 2006 [variant] [runs] [g,g,…] | cec 2017 D [variant] [runs] [F,F,…]"
            );
        }
    }
}
