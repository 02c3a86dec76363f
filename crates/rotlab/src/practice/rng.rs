//! The exercises' random numbers: the same on every platform, from the lesson, kind and number.

/// splitmix64, seeded from the lesson, the kind and the exercise's number: small, the same on
/// every platform, and good enough to pick exercises with.
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
    number: u64,
}

/// Exercises numbered below this draw the "nice" parameters a kind lists (angles whose sines
/// are worked by hand, small whole numbers); later ones draw from finer grids, so that a kind
/// has hundreds of different exercises and cannot be learnt by heart.
pub const NICE_FIRST: u64 = 20;

impl Rng {
    /// The generator for exercise `number` of kind `kind` in lesson `lesson` (FNV-1a of the
    /// three, so neighbouring numbers give unrelated exercises).
    #[must_use]
    pub fn for_exercise(lesson: &str, kind: usize, number: u64) -> Self {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let bytes = lesson
            .bytes()
            .chain((kind as u64).to_le_bytes())
            .chain(number.to_le_bytes());
        for b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        Self { state: h, number }
    }

    /// Whether this exercise is one of the first, which draw "nice" parameters
    /// ([`NICE_FIRST`]).
    #[must_use]
    pub fn nice(&self) -> bool {
        self.number < NICE_FIRST
    }

    /// An angle in degrees, never 0: one of `nice` for the first exercises, later any multiple
    /// of `step` in −180..=180 (`step` divides 180).
    pub fn angle(&mut self, nice: &[i64], step: i64) -> i64 {
        if self.nice() {
            return self.pick(nice);
        }
        let most = 180 / step;
        self.nonzero(-most + 1, most) * step
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A whole number in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// One of `items` (not empty).
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A whole number in `lo..=hi`.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as usize) as i64
    }

    /// A whole number in `lo..=hi` that is not 0.
    pub fn nonzero(&mut self, lo: i64, hi: i64) -> i64 {
        loop {
            let v = self.int(lo, hi);
            if v != 0 {
                return v;
            }
        }
    }
}
