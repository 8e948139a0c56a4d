//! Fixed-size bit masks (OpenVDB's `NodeMask`): the `value_mask` and `child_mask` of nodes.

/// A mask of `WORDS * 64` bits stored as its words, bit `i` in word `i >> 6`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
#[repr(transparent)]
pub struct Mask<const WORDS: usize> {
    words: [u64; WORDS],
}

impl<const WORDS: usize> Default for Mask<WORDS> {
    fn default() -> Self {
        Self::OFF
    }
}

impl<const WORDS: usize> Mask<WORDS> {
    /// Number of bits.
    pub const SIZE: usize = WORDS * 64;
    /// All bits off.
    pub const OFF: Self = Mask { words: [0; WORDS] };
    /// All bits on.
    pub const ON: Self = Mask { words: [!0; WORDS] };

    /// All bits set to `on`.
    #[inline]
    pub const fn filled(on: bool) -> Self {
        if on { Self::ON } else { Self::OFF }
    }

    /// The mask's 64-bit words.
    #[inline(always)]
    pub fn words(&self) -> &[u64; WORDS] {
        &self.words
    }

    /// The mask's 64-bit words, mutable (bit-parallel operations such as morphology).
    #[inline(always)]
    pub fn words_mut(&mut self) -> &mut [u64; WORDS] {
        &mut self.words
    }

    /// Whether bit `i` is on.
    #[inline(always)]
    pub fn is_on(&self, i: usize) -> bool {
        self.words[i >> 6] >> (i & 63) & 1 != 0
    }

    /// Sets bit `i` to `on`.
    #[inline(always)]
    pub fn set(&mut self, i: usize, on: bool) {
        let w = &mut self.words[i >> 6];
        let b = 1u64 << (i & 63);
        if on { *w |= b } else { *w &= !b }
    }

    /// Turns bit `i` on.
    #[inline(always)]
    pub fn set_on(&mut self, i: usize) {
        self.words[i >> 6] |= 1u64 << (i & 63);
    }

    /// Turns bit `i` off.
    #[inline(always)]
    pub fn set_off(&mut self, i: usize) {
        self.words[i >> 6] &= !(1u64 << (i & 63));
    }

    /// Sets every bit to `on`.
    #[inline]
    pub fn fill(&mut self, on: bool) {
        *self = Self::filled(on);
    }

    /// Number of bits on.
    #[inline]
    pub fn count_on(&self) -> u32 {
        self.words.iter().map(|w| w.count_ones()).sum()
    }

    /// True if every bit is on.
    #[inline]
    pub fn is_all_on(&self) -> bool {
        self.words.iter().all(|&w| w == !0)
    }

    /// True if every bit is off.
    #[inline]
    pub fn is_all_off(&self) -> bool {
        self.words.iter().all(|&w| w == 0)
    }

    /// Indices of the bits that are on, ascending.
    #[inline]
    pub fn iter_on(&self) -> BitIter<impl Fn(usize) -> u64 + '_> {
        BitIter::new(WORDS, move |i| self.words[i])
    }

    /// Indices of the bits that are off, ascending.
    #[inline]
    pub fn iter_off(&self) -> BitIter<impl Fn(usize) -> u64 + '_> {
        BitIter::new(WORDS, move |i| !self.words[i])
    }

    /// Indices of the bits that are on, over an owned copy (no borrow of the node).
    #[inline]
    pub fn into_iter_on(self) -> BitIter<impl Fn(usize) -> u64> {
        BitIter::new(WORDS, move |i| self.words[i])
    }
}

/// Ascending indices of the set bits of a word sequence, one `trailing_zeros` per bit.
/// The words come from a function so that one iterator serves on, off and combined masks.
#[derive(Clone)]
pub struct BitIter<F> {
    word_fn: F,
    word_count: usize,
    next_word: usize,
    base: usize,
    current: u64,
}

impl<F: Fn(usize) -> u64> BitIter<F> {
    /// Iterates the set bits of `word_fn(0) .. word_fn(word_count - 1)`.
    #[inline]
    pub fn new(word_count: usize, word_fn: F) -> Self {
        BitIter {
            word_fn,
            word_count,
            next_word: 0,
            base: 0,
            current: 0,
        }
    }
}

impl<F: Fn(usize) -> u64> Iterator for BitIter<F> {
    type Item = usize;

    #[inline(always)]
    fn next(&mut self) -> Option<usize> {
        while self.current == 0 {
            if self.next_word == self.word_count {
                return None;
            }
            self.current = (self.word_fn)(self.next_word);
            self.base = self.next_word << 6;
            self.next_word += 1;
        }
        let bit = self.current.trailing_zeros() as usize;
        self.current &= self.current - 1;
        Some(self.base + bit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_get_count() {
        let mut m = Mask::<8>::OFF;
        assert!(m.is_all_off());
        for i in [0, 1, 63, 64, 200, 511] {
            m.set_on(i);
        }
        assert_eq!(m.count_on(), 6);
        assert!(m.is_on(63) && m.is_on(64) && !m.is_on(65));
        m.set(63, false);
        m.set_off(511);
        assert_eq!(m.iter_on().collect::<Vec<_>>(), vec![0, 1, 64, 200]);
        assert_eq!(m.iter_off().count(), 508);
        assert_eq!(m.into_iter_on().count(), 4);
        m.fill(true);
        assert!(m.is_all_on());
        assert_eq!(m.iter_off().next(), None);
    }

    #[test]
    fn combined_words() {
        let mut a = Mask::<2>::OFF;
        let mut b = Mask::<2>::OFF;
        a.set_on(3);
        b.set_on(100);
        let both: Vec<_> = BitIter::new(2, |i| a.words()[i] | b.words()[i]).collect();
        assert_eq!(both, vec![3, 100]);
    }
}
