//! Scramble seeds for the replicates of a randomized-QMC run, all from one seed.

use crate::hash::hash3;

/// The scramble seed of replicate `replicate` of a randomized-QMC run with seed `seed`: a full
/// 64-bit hash of the pair, so that no two (seed, replicate) pairs share a scramble by
/// construction. Hand-made seeds do: `seed + r` gives run 0's replicate 1 and run 1's replicate
/// 0 the same scramble, and `seed ^ r` does the same for seeds that differ in their low bits,
/// so two runs of a study would share most of their replicates and the replicates would not be
/// independent.
///
/// Use it to build replicate `r`'s source for the replicated estimators
/// (`mc_estimate::replicated`, `run_replicated_until`, which call `make_source(r)` for
/// r = 0, 1, …):
///
/// ```
/// use mc_qmc::{replicate_seed, PointSet, Sequence, Sobol, SobolScramble};
/// let seed = 2026;
/// let make_source = |r: u64| Sequence::strict(Sobol::new(SobolScramble::Owen, replicate_seed(seed, r)));
/// let (a, b) = (make_source(0), make_source(1));
/// assert_ne!(a.point_set().seed(), b.point_set().seed());
/// assert_ne!(replicate_seed(0, 1), replicate_seed(1, 0));
/// ```
#[inline]
pub const fn replicate_seed(seed: u64, replicate: u64) -> u64 {
    hash3(seed, 0x007e_911c_a7e5_eed5, replicate)
}

/// The scramble seeds of replicates 0, 1, 2, … of a run with seed `seed`: `replicate_seed(seed,
/// r)` for each `r` in turn (an endless iterator; take as many as there are replicates).
///
/// ```
/// use mc_qmc::{replicate_seed, replicate_seeds};
/// let seeds: Vec<u64> = replicate_seeds(7).take(3).collect();
/// assert_eq!(seeds, [replicate_seed(7, 0), replicate_seed(7, 1), replicate_seed(7, 2)]);
/// ```
#[inline]
pub fn replicate_seeds(seed: u64) -> ReplicateSeeds {
    ReplicateSeeds { seed, next: 0 }
}

/// The iterator of [`replicate_seeds`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReplicateSeeds {
    seed: u64,
    next: u64,
}

impl ReplicateSeeds {
    /// The replicate whose seed comes next.
    #[inline]
    pub const fn next_replicate(&self) -> u64 {
        self.next
    }
}

impl Iterator for ReplicateSeeds {
    type Item = u64;

    #[inline]
    fn next(&mut self) -> Option<u64> {
        let seed = replicate_seed(self.seed, self.next);
        self.next = self.next.wrapping_add(1);
        Some(seed)
    }

    #[inline]
    fn size_hint(&self) -> (usize, Option<usize>) {
        (usize::MAX, None)
    }
}
