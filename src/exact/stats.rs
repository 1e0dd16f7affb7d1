//! Counters of how each exact sign was settled (SPEC section 2: "every rung keeps counters").
//!
//! Thread-local, so a test or a benchmark reads exactly its own decisions; `snapshot` and
//! `reset` are cheap. A parallel batch sums the snapshots of its workers.

use std::cell::Cell;

/// The rung of the number ladder that decided a sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rung {
    SqrtSum = 0,
    OneRoot = 1,
    Real = 2,
}

/// How a sign was settled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Settled {
    /// A double-precision interval excluded zero.
    Filter = 0,
    /// Big-integer interval refinement at increasing precision excluded zero.
    Refinement = 1,
    /// The value was recognised as exactly zero symbolically (folded to no terms).
    SymbolicZero = 2,
    /// Zero proven by a separation bound (the `Real` rung).
    SeparationBound = 3,
    /// Zero proven exactly in the tower of quadratic extensions (the `Real` rung,
    /// `exact::tower`).
    Algebraic = 4,
}

/// Counts per method for one rung.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct MethodCounts {
    pub filter: u64,
    pub refinement: u64,
    pub symbolic_zero: u64,
    pub separation_bound: u64,
    /// Zeros proved in the tower of quadratic extensions.
    pub algebraic: u64,
}

impl MethodCounts {
    pub fn total(&self) -> u64 {
        self.filter + self.refinement + self.symbolic_zero + self.separation_bound + self.algebraic
    }
}

/// A snapshot of all counters of this thread.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct SignCounters {
    pub sqrt_sum: MethodCounts,
    pub one_root: MethodCounts,
    pub real: MethodCounts,
}

thread_local! {
    static COUNTS: Cell<[[u64; 5]; 3]> = const { Cell::new([[0; 5]; 3]) };
}

/// Record one settled sign.
#[inline]
pub fn record(rung: Rung, how: Settled) {
    COUNTS.with(|c| {
        let mut a = c.get();
        a[rung as usize][how as usize] += 1;
        c.set(a);
    });
}

/// The counters of this thread.
pub fn snapshot() -> SignCounters {
    let a = COUNTS.with(|c| c.get());
    let m = |r: [u64; 5]| MethodCounts {
        filter: r[0],
        refinement: r[1],
        symbolic_zero: r[2],
        separation_bound: r[3],
        algebraic: r[4],
    };
    SignCounters {
        sqrt_sum: m(a[0]),
        one_root: m(a[1]),
        real: m(a[2]),
    }
}

/// Set this thread's counters to `c` (a snapshot taken earlier).
pub(crate) fn restore(c: &SignCounters) {
    let m = |r: &MethodCounts| {
        [
            r.filter,
            r.refinement,
            r.symbolic_zero,
            r.separation_bound,
            r.algebraic,
        ]
    };
    COUNTS.with(|k| k.set([m(&c.sqrt_sum), m(&c.one_root), m(&c.real)]));
}

/// Set this thread's counters to zero.
pub fn reset() {
    COUNTS.with(|c| c.set([[0; 5]; 3]));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_per_method() {
        reset();
        record(Rung::SqrtSum, Settled::Filter);
        record(Rung::SqrtSum, Settled::Filter);
        record(Rung::SqrtSum, Settled::SymbolicZero);
        record(Rung::Real, Settled::SeparationBound);
        let s = snapshot();
        assert_eq!(s.sqrt_sum.filter, 2);
        assert_eq!(s.sqrt_sum.symbolic_zero, 1);
        assert_eq!(s.sqrt_sum.total(), 3);
        assert_eq!(s.real.separation_bound, 1);
        reset();
        assert_eq!(snapshot(), SignCounters::default());
    }
}
