//! The bootstrap's random indices, defined here bit for bit so no `rand` upgrade can move them.
//!
//! - **Key**: the 32-byte ChaCha key is four SplitMix64 outputs of the caller's seed (state
//!   `seed`, each output written little-endian), passed to `SeedableRng::from_seed`, which only
//!   copies it: `seed_from_u64`'s expansion belongs to `rand_core` and may change with it.
//! - **Stream**: `rand_chacha::ChaCha8Rng` (ChaCha with 8 rounds, 64-bit block counter from 0,
//!   stream 0), read only through `Rng::next_u64` (`RngCore` before rand_core 0.10): two
//!   consecutive 32-bit keystream words, the first as the low half.
//! - **Index in `0..n`**: Lemire's multiply-shift with rejection ("Fast random integer
//!   generation in an interval", ACM TOMACS 29(1), 2019): `m = x·n` as a 128-bit product of a
//!   draw `x`; if its low 64 bits are below `2⁶⁴ mod n` draw again; the index is the high 64
//!   bits. Unbiased, and nearly always one draw.

use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One step of SplitMix64 (Vigna's reference code): advances `state`, returns the output.
pub(crate) fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The bootstrap's generator: see the module's documentation.
pub(crate) struct IndexRng(ChaCha8Rng);

impl IndexRng {
    pub(crate) fn new(seed: u64) -> Self {
        let mut state = seed;
        let mut key = [0u8; 32];
        for chunk in key.chunks_exact_mut(8) {
            chunk.copy_from_slice(&splitmix64(&mut state).to_le_bytes());
        }
        Self(ChaCha8Rng::from_seed(key))
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// A uniform index in `0..n`; `n` must be at least 1.
    pub(crate) fn below(&mut self, n: u64) -> u64 {
        debug_assert!(n > 0);
        let mut m = u128::from(self.next_u64()) * u128::from(n);
        if (m as u64) < n {
            let threshold = n.wrapping_neg() % n; // 2⁶⁴ mod n
            while (m as u64) < threshold {
                m = u128::from(self.next_u64()) * u128::from(n);
            }
        }
        (m >> 64) as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference() {
        // Vigna's splitmix64.c from state 0: 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4.
        let mut s = 0;
        assert_eq!(splitmix64(&mut s), 0xe220_a839_7b1d_cdaf);
        assert_eq!(splitmix64(&mut s), 0x6e78_9e6a_a1b9_65f4);
    }

    #[test]
    fn the_stream_is_pinned() {
        // An independent ChaCha8 in Python (RFC 8439's quarter round, 8 rounds, 64-bit counter,
        // nonce 0): reference/bootstrap_ref.py, keyed as above from seed 42.
        let mut r = IndexRng::new(42);
        let got: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        assert_eq!(got, STREAM_42);
        // Across rand_chacha's 4-block buffer: draws 31, 32, 33 (a block is 8 draws).
        let mut r = IndexRng::new(42);
        let got: Vec<u64> = (0..34).map(|_| r.next_u64()).collect();
        assert_eq!(&got[31..34], &STREAM_42_31_33);
    }

    const STREAM_42: [u64; 3] = [
        0x3115_9ef9_87c9_1afc,
        0x1755_9844_b416_9001,
        0xf7d0_afbf_9ad9_a69f,
    ];
    const STREAM_42_31_33: [u64; 3] = [
        0xea89_20dc_beef_b700,
        0x94ad_96ac_7e5f_1558,
        0x1560_1912_2d4b_b141,
    ];

    #[test]
    fn below_stays_in_range_and_rejects_the_biased_draws() {
        let mut r = IndexRng::new(7);
        for n in [1, 2, 3, 10, 1 << 40, u64::MAX] {
            for _ in 0..100 {
                assert!(r.below(n) < n);
            }
        }
        assert_eq!(r.below(1), 0);
        // n = 2⁶³ + 1 rejects almost half the draws: the indices must still be uniform over
        // the two halves.
        let n = (1u64 << 63) + 1;
        let high = (0..4000).filter(|_| r.below(n) >= n / 2).count();
        assert!((1800..2200).contains(&high), "{high}");
    }
}
