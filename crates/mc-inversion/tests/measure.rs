//! Prints the measured figures of the 2D table and the alias table in the crate docs:
//! `cargo test -p mc-inversion --release --test measure -- --ignored --nocapture`.
//!
//! The 1D samplers' accuracy and monotonicity tables are printed from the catalogue's list of
//! them: `cargo test -p xtask --release -- --ignored --nocapture print_`.

mod common;

use common::uniform_grid;

#[test]
#[ignore = "prints the 2D and alias figures; run in release with --nocapture"]
fn print_table_figures() {
    use mc_core::Vector2;
    use mc_inversion::{AliasTable, PiecewiseConstant2D};
    #[rustfmt::skip]
    let values = [
        0.0, 0.0, 0.0, 0.0, 0.0,
        1.0, 0.0, 2.0, 0.0, 3.0,
        0.0, 0.0, 7.0, 0.0, 0.5,
        4.0, 0.0, 0.0, 1e-6, 0.0,
    ];
    let v32: Vec<f32> = values.iter().map(|&v| v as f32).collect();
    let v64: Vec<f64> = v32.iter().map(|&v| v as f64).collect();
    let m32 = PiecewiseConstant2D::<f32>::new(&v32, 5, 4, [-2.0, 1.0], [3.0, 5.0]).unwrap();
    let m64 = PiecewiseConstant2D::<f64>::new(&v64, 5, 4, [-2.0, 1.0], [3.0, 5.0]).unwrap();
    let g32: Vec<f32> = uniform_grid::<f32>().into_iter().step_by(64).collect();
    let (mut ulps, mut rt32, mut rt64) = (0u64, 0.0f64, 0.0f64);
    for &a in &g32 {
        for &b in &g32 {
            let p = m32.sample([a, b]);
            let q = m64.sample([a as f64, b as f64]);
            ulps = ulps.max(mc_core::ulp::ulps_from_reference(p.x(), q.x()));
            ulps = ulps.max(mc_core::ulp::ulps_from_reference(p.y(), q.y()));
            let back = m32.invert(p);
            rt32 = rt32.max(((back[0] - a).abs().max((back[1] - b).abs()) / f32::EPSILON) as f64);
            let back = m64.invert(q);
            rt64 =
                rt64.max((back[0] - a as f64).abs().max((back[1] - b as f64).abs()) / f64::EPSILON);
        }
    }
    println!("| PiecewiseConstant2D 5×4 with zeros | {ulps} | raw ε {rt32:.2} | raw ε {rt64:.2} |");
    let w: Vec<f32> = [0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 3.0, 0.0, 0.0, 0.37, 11.0].to_vec();
    let a32 = AliasTable::<f32>::new(&w).unwrap();
    let w64: Vec<f64> = w.iter().map(|&v| v as f64).collect();
    let a64 = AliasTable::<f64>::new(&w64).unwrap();
    let total: f64 = w64.iter().sum();
    let mut pmf_ulps = 0;
    for (i, &wi) in w64.iter().enumerate() {
        pmf_ulps = pmf_ulps.max(mc_core::ulp::ulps_from_reference(a32.pmf(i), wi / total));
    }
    let mut remaining_ulps = 0;
    for &u in &uniform_grid::<f32>() {
        let (d, e) = (a32.sample_discrete(u), a64.sample_discrete(u as f64));
        assert_eq!(d.index, e.index);
        remaining_ulps = remaining_ulps.max(mc_core::ulp::ulps_from_reference(
            d.remaining_u,
            e.remaining_u,
        ));
    }
    println!(
        "| AliasTable (12 weights, 7 zero) | pmf {pmf_ulps}, remaining u {remaining_ulps} | | |"
    );
}
