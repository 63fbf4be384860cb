//! Discrete sampling (alias table, piecewise-constant bins) and the 2D table, in f32 and f64.

mod common;

use common::uniform_grid;
use mc_core::{Float, Vector2};
use mc_inversion::{AliasTable, DiscreteSampler, PiecewiseConstant1D, PiecewiseConstant2D};
use proptest::prelude::*;

/// Leading, interior and trailing zeros.
const WEIGHTS: [f64; 10] = [0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 3.0, 0.0, 0.0];

fn weights<F: Float>(w: &[f64]) -> Vec<F> {
    w.iter().map(|&x| F::from_f64(x)).collect()
}

fn check_discrete<F: Float>(name: &str, s: &dyn DiscreteSampler<F>, w: &[f64]) {
    let total: f64 = w.iter().sum();
    let us = uniform_grid::<F>();
    let mut counts = vec![0usize; w.len()];
    let mut remaining_sum = vec![0.0f64; w.len()];
    for &u in &us {
        let d = s.sample_discrete(u);
        assert!(
            d.index < s.len(),
            "{name} [{}]: index {} at u = {u:e}",
            F::NAME,
            d.index
        );
        assert!(
            w[d.index] > 0.0,
            "{name} [{}]: zero-weight index {} at u = {u:e}",
            F::NAME,
            d.index
        );
        assert!(
            d.probability > F::ZERO && d.probability == s.pmf(d.index),
            "{name}"
        );
        assert!(
            d.remaining_u >= F::ZERO && d.remaining_u < F::ONE,
            "{name}: remaining {:e}",
            d.remaining_u
        );
        counts[d.index] += 1;
        remaining_sum[d.index] += d.remaining_u.into_f64();
    }
    let m = us.len() as f64;
    for (i, &wi) in w.iter().enumerate() {
        let expected = wi / total;
        assert!(
            (s.pmf(i).into_f64() - expected).abs() <= 1e-7 * expected,
            "{name}: pmf({i})"
        );
        // Every outcome gets its share of the grid up to one grid step per slot.
        let frequency = counts[i] as f64 / m;
        assert!(
            (frequency - expected).abs() <= (w.len() as f64 + 12.0) / m,
            "{name} [{}]: frequency of {i} is {frequency}, pmf {expected}",
            F::NAME
        );
        if counts[i] > 1000 {
            let mean = remaining_sum[i] / counts[i] as f64;
            assert!(
                (mean - 0.5).abs() <= 0.01,
                "{name}: mean remaining u of {i} is {mean}"
            );
        }
    }
    assert_eq!(s.pmf(w.len()), F::ZERO);
    assert!(!s.is_empty());
}

fn discrete_invariants<F: Float>() {
    for w in [
        &WEIGHTS[..],
        &[5.0],
        &[1e-300, 1.0, 0.0],
        &[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
    ] {
        let w: Vec<f64> = w.iter().map(|&x| F::from_f64(x).into_f64()).collect();
        let table = weights::<F>(&w);
        let alias = AliasTable::<F>::new(&table).unwrap();
        check_discrete("AliasTable", &alias, &w);
        for (i, &wi) in w.iter().enumerate() {
            let u = alias.invert(i);
            if wi > 0.0 {
                assert_eq!(alias.sample(u), i, "AliasTable: sample(invert({i}))");
                assert_eq!(alias.pdf(i), alias.pmf(i));
            } else {
                assert!(u.is_nan());
            }
        }
        assert!(alias.invert(w.len()).is_nan());
        let bins = PiecewiseConstant1D::<F>::new(&table, F::ZERO, F::ONE).unwrap();
        check_discrete("PiecewiseConstant1D", &bins, &w);
        // Monotone in u, and the remaining u is the position in the bin.
        let mut previous = 0;
        for &u in &uniform_grid::<F>() {
            let d = bins.sample_discrete(u);
            assert!(d.index >= previous);
            previous = d.index;
            let x = bins.sample(u);
            assert_eq!(bins.bin_of(x), d.index);
        }
    }
}

#[test]
fn discrete_invariants_f32() {
    discrete_invariants::<f32>();
}

#[test]
fn discrete_invariants_f64() {
    discrete_invariants::<f64>();
}

fn map_invariants<F: Float>() {
    // 5 columns × 4 rows, with a zero row, a zero column and scattered zeros.
    #[rustfmt::skip]
    let values = [
        0.0, 0.0, 0.0, 0.0, 0.0,
        1.0, 0.0, 2.0, 0.0, 3.0,
        0.0, 0.0, 7.0, 0.0, 0.5,
        4.0, 0.0, 0.0, 1e-6, 0.0,
    ];
    let (min, max) = (
        [F::from_f64(-2.0), F::ONE],
        [F::from_f64(3.0), F::from_f64(5.0)],
    );
    let map = PiecewiseConstant2D::<F>::new(&weights::<F>(&values), 5, 4, min, max).unwrap();
    assert_eq!((map.width(), map.height()), (5, 4));
    assert_eq!(map.domain(), (min, max));
    let total: f64 = values.iter().sum();
    assert!((map.integral() - total).abs() <= 1e-6, "cell area is 1");
    let grid: Vec<F> = uniform_grid::<F>()
        .into_iter()
        .step_by(257)
        .chain([F::ONE_MINUS_EPSILON])
        .collect();
    for &u0 in &grid {
        for &u1 in &grid {
            let u = [u0, u1];
            let p = map.sample(u);
            let (x, y) = (p.x(), p.y());
            assert!(x.is_finite() && y.is_finite());
            assert!(
                min[0] <= x && x <= max[0] && min[1] <= y && y <= max[1],
                "{p:?}"
            );
            let pdf = map.pdf(p);
            assert!(pdf > F::ZERO, "zero cell returned: {p:?} at {u:?}");
            assert_eq!(map.sample_with_pdf(u), (p, pdf));
            let back = map.invert(p);
            for k in 0..2 {
                let err = (back[k].into_f64() - u[k].into_f64()).abs();
                let tolerance = 8.0 * F::epsilon().into_f64() * (1.0 + total);
                assert!(err <= tolerance, "invert(sample({u:?})) = {back:?}");
            }
        }
    }
    // ∫∫ pdf = 1 by the midpoint rule on a grid aligned with the cells.
    let n = 200;
    let (w, h) = (5.0 / n as f64, 4.0 / n as f64);
    let mut integral = 0.0;
    for i in 0..n {
        for j in 0..n {
            let p = F::Vec2::new(
                F::from_f64(-2.0 + (i as f64 + 0.5) * w),
                F::from_f64(1.0 + (j as f64 + 0.5) * h),
            );
            integral += map.pdf(p).into_f64() * w * h;
        }
    }
    assert!((integral - 1.0).abs() <= 1e-5, "∫∫pdf = {integral}");
    assert_eq!(map.pdf(F::Vec2::new(F::from_f64(-2.5), F::TWO)), F::ZERO);
    assert_eq!(map.pdf(F::Vec2::new(F::ZERO, F::nan())), F::ZERO);
}

#[test]
fn map_invariants_f32() {
    map_invariants::<f32>();
}

#[test]
fn map_invariants_f64() {
    map_invariants::<f64>();
}

fn sparse_weights() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(prop_oneof![3 => Just(0.0f64), 1 => 1e-3f64..1e3], 1..64)
        .prop_filter("not all zero", |w| w.iter().any(|&x| x > 0.0))
}

fn uniform<F: Float>() -> impl Strategy<Value = F> {
    any::<u64>().prop_map(F::from_canonical_u64)
}

proptest! {
    #[test]
    fn alias_never_returns_zero_weight(w in sparse_weights(), u in uniform::<f64>()) {
        for table in [AliasTable::<f64>::new(&w).unwrap()] {
            let sum: f64 = (0..table.len()).map(|i| table.pmf(i)).sum();
            prop_assert!((sum - 1.0).abs() <= 1e-12);
            for v in [u, 0.0, f64::ONE_MINUS_EPSILON] {
                let d = table.sample_discrete(v);
                prop_assert!(w[d.index] > 0.0 && d.probability == table.pmf(d.index));
                prop_assert!(d.remaining_u >= 0.0 && d.remaining_u < 1.0);
            }
        }
        let w32: Vec<f32> = w.iter().map(|&x| x as f32).collect();
        let table = AliasTable::<f32>::new(&w32).unwrap();
        for v in [u as f32, 0.0, f32::ONE_MINUS_EPSILON] {
            let v = v.clamp_below_one();
            let d = table.sample_discrete(v);
            prop_assert!(w[d.index] > 0.0 && d.probability == table.pmf(d.index));
            prop_assert!(d.remaining_u >= 0.0 && d.remaining_u < 1.0);
        }
    }

    #[test]
    fn map_never_returns_zero_cell(w in sparse_weights(), width in 1usize..8, u0 in uniform::<f64>(), u1 in uniform::<f64>()) {
        let height = w.len() / width;
        prop_assume!(height >= 1 && w[..width * height].iter().any(|&x| x > 0.0));
        let values = &w[..width * height];
        let map = PiecewiseConstant2D::<f64>::new(values, width, height, [0.0, -1.0], [2.0, 1.0]).unwrap();
        let values32: Vec<f32> = values.iter().map(|&x| x as f32).collect();
        let map32 = PiecewiseConstant2D::<f32>::new(&values32, width, height, [0.0, -1.0], [2.0, 1.0]).unwrap();
        for u in [[u0, u1], [0.0, 0.0], [f64::ONE_MINUS_EPSILON; 2], [0.0, f64::ONE_MINUS_EPSILON]] {
            let (p, pdf) = map.sample_with_pdf(u);
            prop_assert!(pdf > 0.0 && pdf == map.pdf(p));
            let u32 = [(u[0] as f32).clamp_below_one(), (u[1] as f32).clamp_below_one()];
            let (p, pdf) = map32.sample_with_pdf(u32);
            prop_assert!(pdf > 0.0 && pdf == map32.pdf(p));
        }
    }
}

/// A bin or segment that ends at 0 on a domain starting far from 0: rounding `x` near the
/// end lands on 0 (the next bin), and the fix-up must come back across the whole gap that
/// `bin_of`'s own rounding leaves, not one ulp of 0 at a time.
fn boundary_at_zero<F: Float>() {
    let top = F::ONE_MINUS_EPSILON;
    let bins = PiecewiseConstant1D::<F>::new(&weights::<F>(&[0.0, 1.0, 0.0, 0.0]), -F::ONE, F::ONE)
        .unwrap();
    let (x, pdf) = bins.sample_with_pdf(top);
    assert!(
        x < F::ZERO && pdf == F::TWO && bins.pdf(x) == pdf,
        "{x:e} {pdf:e}"
    );
    let ramp =
        mc_inversion::PiecewiseLinear1D::<F>::new(&weights::<F>(&[1.0, 0.0, 0.0]), -F::ONE, F::ONE)
            .unwrap();
    let x = ramp.sample(top);
    assert!(x < F::ZERO && ramp.pdf(x) > F::ZERO, "{x:e}");
    let map = PiecewiseConstant2D::<F>::new(
        &weights::<F>(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
        2,
        4,
        [F::ZERO, -F::ONE],
        [F::TWO, F::ONE],
    )
    .unwrap();
    for u in [[F::ZERO, F::ZERO], [top, top], [F::ZERO, top]] {
        let (p, pdf) = map.sample_with_pdf(u);
        assert!(
            p.y() < F::ZERO && pdf > F::ZERO && map.pdf(p) == pdf,
            "{p:?}"
        );
    }
}

#[test]
fn boundary_at_zero_f32() {
    boundary_at_zero::<f32>();
}

#[test]
fn boundary_at_zero_f64() {
    boundary_at_zero::<f64>();
}

/// The index-only path (`sample`, `sample_slice`) agrees with `sample_discrete` bit for bit,
/// never returns a zero weight, and the slice form rejects mismatched lengths.
fn alias_index_paths<F: Float>() {
    let mut shapes: Vec<Vec<f64>> = vec![
        WEIGHTS.to_vec(),
        vec![5.0],
        vec![1e-300, 1.0, 0.0],
        vec![1.0; 7],
    ];
    let mut spike = vec![1e-6; 3000];
    spike[17] = 1e6;
    spike[2999] = 0.0;
    shapes.push(spike);
    for w in shapes {
        let w: Vec<f64> = w.iter().map(|&x| F::from_f64(x).into_f64()).collect();
        let table = AliasTable::<F>::new(&weights::<F>(&w)).unwrap();
        let mut us = uniform_grid::<F>();
        us.extend([F::ZERO, F::ONE_MINUS_EPSILON]);
        if !cfg!(debug_assertions) {
            // Outside [0, 1) on purpose: the index path saturates. Debug builds assert that
            // every `sample` gets a uniform in [0, 1), so these run in release only.
            us.extend([F::ONE, F::nan(), -F::ONE]);
        }
        let mut out = vec![usize::MAX; us.len()];
        table.sample_slice(&us, &mut out).unwrap();
        for (&u, &index) in us.iter().zip(&out) {
            assert_eq!(index, table.sample(u), "u = {u:e}");
            assert!(w[index] > 0.0, "zero-weight index {index} at u = {u:e}");
            if u >= F::ZERO && u < F::ONE {
                assert_eq!(index, table.sample_discrete(u).index, "u = {u:e}");
            }
        }
        let error = table.sample_slice(&us, &mut out[1..]).unwrap_err();
        assert_eq!((error.inputs, error.outputs), (us.len(), us.len() - 1));
    }
}

#[test]
fn alias_index_paths_f32() {
    alias_index_paths::<f32>();
}

#[test]
fn alias_index_paths_f64() {
    alias_index_paths::<f64>();
}
