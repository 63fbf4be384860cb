//! The chunk partition: which rank computes which item, and the waves. Pure functions, no MPI.

use mc_distributed::partition::{
    ITEMS_PER_RANK_PER_WAVE, ITEMS_PER_WAVE, items_of_rank, owner, wave_bounds,
};

/// Every item of `range` is computed by exactly one rank, the one `owner` names; each rank's
/// items increase; the ranks' counts differ by at most one; a rank beyond the items has none.
fn check_partition(range: core::ops::Range<u64>, ranks: u64) {
    let mut times_seen = vec![0u32; (range.end - range.start) as usize];
    let mut counts = Vec::new();
    for rank in 0..ranks {
        let items: Vec<u64> = items_of_rank(range.clone(), ranks, rank).collect();
        assert!(
            items.windows(2).all(|pair| pair[0] < pair[1]),
            "{range:?} {ranks} {rank}"
        );
        for &item in &items {
            assert!(range.contains(&item), "{item} outside {range:?}");
            assert_eq!(owner(item, ranks), rank, "{item} on {ranks} ranks");
            times_seen[(item - range.start) as usize] += 1;
        }
        counts.push(items.len() as u64);
    }
    assert!(
        times_seen.iter().all(|&times| times == 1),
        "{range:?} on {ranks} ranks: {times_seen:?}"
    );
    let (least, most) = (counts.iter().min().unwrap(), counts.iter().max().unwrap());
    assert!(
        most - least <= 1,
        "{range:?} on {ranks} ranks: counts {counts:?}"
    );
    let length = range.end - range.start;
    if length < ranks {
        assert_eq!(
            counts.iter().filter(|&&count| count == 0).count() as u64,
            ranks - length
        );
    }
}

#[test]
fn every_item_exactly_once_for_small_counts() {
    for ranks in 1..=9 {
        for items in 0..=40 {
            check_partition(0..items, ranks);
        }
    }
}

#[test]
fn ranges_that_do_not_start_at_a_multiple_of_the_ranks() {
    for ranks in 1..=7 {
        for start in 0..15 {
            for length in 0..20 {
                check_partition(start..start + length, ranks);
            }
        }
    }
}

#[test]
fn three_chunks_on_four_ranks_leave_one_rank_idle() {
    let lists: Vec<Vec<u64>> = (0..4)
        .map(|rank| items_of_rank(0..3, 4, rank).collect())
        .collect();
    assert_eq!(lists, [vec![0], vec![1], vec![2], vec![]]);
    assert_eq!(items_of_rank(0..0, 4, 0).count(), 0);
}

#[test]
fn a_rank_number_beyond_the_ranks_owns_nothing() {
    assert_eq!(items_of_rank(0..100, 4, 4).count(), 0);
    assert_eq!(items_of_rank(0..100, 4, u64::MAX).count(), 0);
}

#[test]
fn ranges_near_the_top_of_u64() {
    check_partition(u64::MAX - 10..u64::MAX, 3);
}

#[test]
fn waves_cover_the_items_in_order_and_keep_the_partition() {
    for ranks in [1, 2, 3, 4, 7] {
        for items in [0, 1, 1023, 1024, 1025, 2048 * ranks + 5, 3 * 1024 * ranks] {
            let waves: Vec<_> = wave_bounds(items, ranks).collect();
            let mut next = 0;
            for wave in &waves {
                assert_eq!(wave.start, next);
                assert!(wave.end > wave.start);
                assert!(wave.end - wave.start <= ranks * ITEMS_PER_RANK_PER_WAVE);
                next = wave.end;
            }
            assert_eq!(next, items, "{ranks} ranks, {items} items");
            // A rank's items, wave after wave, are its items of the whole run.
            for rank in 0..ranks {
                let by_wave: Vec<u64> = waves
                    .iter()
                    .flat_map(|wave| items_of_rank(wave.clone(), ranks, rank))
                    .collect();
                let whole: Vec<u64> = items_of_rank(0..items, ranks, rank).collect();
                assert_eq!(by_wave, whole);
            }
        }
    }
}

#[test]
fn waves_stay_bounded_with_many_ranks() {
    for ranks in [1 << 10, 1 << 11, 3000, 1 << 20, 1 << 21] {
        let first = wave_bounds(u64::MAX, ranks).next().unwrap();
        let length = first.end - first.start;
        assert!(length >= ranks, "every rank gets an item per wave");
        assert!(
            length <= ITEMS_PER_WAVE.max(ranks),
            "{ranks} ranks: wave of {length}"
        );
    }
}
