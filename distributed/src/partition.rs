//! Which rank computes which work item (a chunk of samples, or an RQMC replicate).
//!
//! **Round robin:** item `c` belongs to rank `c mod ranks`. Every rank gets ⌊items/ranks⌋ or
//! ⌈items/ranks⌉ items (so chunks of equal cost balance to within one chunk), a rank whose
//! number is at least `items` gets none, and the assignment does not depend on how the items
//! are grouped into [waves](wave_bounds). The assignment changes only *where* an item's
//! accumulator is computed, never its value nor the order in which rank 0 merges them.

use core::ops::Range;

/// The most items a rank computes between two gathers.
pub const ITEMS_PER_RANK_PER_WAVE: u64 = 1024;

/// The most items of a wave, whatever the number of ranks (while there are fewer ranks than
/// this): it bounds what rank 0 holds at once (one serialized accumulator, about 220 bytes,
/// per item of the wave) and keeps a wave's bytes within MPI's `int` counts.
pub const ITEMS_PER_WAVE: u64 = 1 << 20;

/// The rank that computes item `item` out of `ranks` (`ranks` ≥ 1): `item mod ranks`.
///
/// ```
/// assert_eq!(mc_distributed::partition::owner(7, 4), 3);
/// ```
#[inline]
pub const fn owner(item: u64, ranks: u64) -> u64 {
    item % ranks
}

/// The items of `items` that rank `rank` of `ranks` computes, in increasing order: those `c`
/// with `c mod ranks = rank`. Empty when `rank ≥ ranks` or no item of the range is the rank's.
///
/// ```
/// use mc_distributed::partition::items_of_rank;
/// assert_eq!(items_of_rank(0..7, 4, 1).collect::<Vec<_>>(), [1, 5]);
/// assert_eq!(items_of_rank(0..3, 4, 3).count(), 0); // 3 chunks on 4 ranks: rank 3 idles
/// assert_eq!(items_of_rank(8..13, 4, 1).collect::<Vec<_>>(), [9]);
/// ```
pub fn items_of_rank(items: Range<u64>, ranks: u64, rank: u64) -> impl Iterator<Item = u64> {
    let ranks = ranks.max(1);
    // The first item ≥ items.start that is ≡ rank (mod ranks); none if rank ≥ ranks.
    let offset = (rank % ranks + ranks - items.start % ranks) % ranks;
    let first = if rank < ranks {
        items.start.saturating_add(offset)
    } else {
        items.end
    };
    (first..items.end.max(first)).step_by(ranks as usize)
}

/// The waves of a run of `items` items on `ranks` ranks: consecutive ranges of `ranks · k`
/// items (the last one shorter), covering `0..items` in order, with k items per rank:
/// [`ITEMS_PER_RANK_PER_WAVE`], or fewer (at least 1) to keep a wave within [`ITEMS_PER_WAVE`].
///
/// ```
/// use mc_distributed::partition::wave_bounds;
/// assert_eq!(wave_bounds(5000, 2).collect::<Vec<_>>(), [0..2048, 2048..4096, 4096..5000]);
/// assert_eq!(wave_bounds(0, 2).count(), 0);
/// ```
pub fn wave_bounds(items: u64, ranks: u64) -> impl Iterator<Item = Range<u64>> {
    let ranks = ranks.max(1);
    let per_rank = (ITEMS_PER_WAVE / ranks).clamp(1, ITEMS_PER_RANK_PER_WAVE);
    let wave = ranks.saturating_mul(per_rank);
    (0..items.div_ceil(wave)).map(move |index| {
        let start = index * wave;
        start..items.min(start.saturating_add(wave))
    })
}
