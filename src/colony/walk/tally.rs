//! Which way the fast walk took each move, counted in test builds only (a no-op otherwise),
//! so that the property test can show that it held every way of the fast walk to the
//! reference, not only the common ones.

/// A way through [`super::fast`]: how τ^α and η^β were read (once per walk), and how each
/// move was decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Way {
    /// τ^α read from the table of every edge (after an eager update).
    UpToDate,
    /// τ^α caught up as it is read (after a lazy update).
    CatchingUp,
    /// η^β of Eq. 3 with d the step (two values).
    EtaStep,
    /// η^β from a per-cell table (η' with d_Sj Euclidean, or 1/d_jT).
    EtaTable,
    /// The same table, filled as it is read (a map above `EAGER_CELLS`).
    EtaTableFilledOnRead,
    /// η' with d_Sj the distance travelled, computed per step.
    EtaTravelled,
    /// From the peak table, with one, two or three guided moves.
    PeakLone,
    PeakTwo,
    PeakThree,
    /// At the ant's peak with no table (a large map): the guided moves without the marks.
    AheadWithoutTable,
    /// One, two, three or more guided candidates.
    GuidedLone,
    GuidedTwo,
    GuidedThree,
    GuidedMore,
    /// No guided candidate: the roulette over one, two, three or more others.
    FallbackLone,
    FallbackTwo,
    FallbackThree,
    FallbackMore,
    /// Eq. 9's best shared by several candidates (a draw breaks the tie).
    TieForTheBest,
    /// A dead end: the ant stepped back, or died.
    SteppedBack,
    Died,
}

#[cfg(test)]
impl Way {
    pub const ALL: [Way; 21] = [
        Way::UpToDate,
        Way::CatchingUp,
        Way::EtaStep,
        Way::EtaTable,
        Way::EtaTableFilledOnRead,
        Way::EtaTravelled,
        Way::PeakLone,
        Way::PeakTwo,
        Way::PeakThree,
        Way::AheadWithoutTable,
        Way::GuidedLone,
        Way::GuidedTwo,
        Way::GuidedThree,
        Way::GuidedMore,
        Way::FallbackLone,
        Way::FallbackTwo,
        Way::FallbackThree,
        Way::FallbackMore,
        Way::TieForTheBest,
        Way::SteppedBack,
        Way::Died,
    ];
}

#[cfg(test)]
thread_local! {
    static COUNTS: std::cell::Cell<[u64; Way::ALL.len()]> =
        const { std::cell::Cell::new([0; Way::ALL.len()]) };
}

/// Counts one use of `way` on this thread (test builds only).
#[inline(always)]
pub fn tally(way: Way) {
    #[cfg(test)]
    COUNTS.with(|c| {
        let mut counts = c.get();
        counts[way as usize] += 1;
        c.set(counts);
    });
    #[cfg(not(test))]
    let _ = way;
}

/// The counts of this thread so far, by [`Way::ALL`], set back to zero.
#[cfg(test)]
pub fn take() -> [u64; Way::ALL.len()] {
    COUNTS.with(|c| c.replace([0; Way::ALL.len()]))
}
