//! What a controller remembers, and where: its memory, and the steps it
//! evaluated in its own two slots ([`super::Controller::evaluate_kept`]).
//! Committing a kept step makes that slot's memory the controller's, so the
//! memory is not copied: a copy right after the step was written reads it
//! back in wider loads than the ones that stored it, which the processor
//! cannot forward from its store buffer (docs/performance.md, "Where the
//! N = 1 step waits").

use super::step::{ControllerState, Memory, Step};

#[derive(Clone, Debug)]
pub(crate) struct Kept<const N: usize> {
    /// The memory given to `set_state` or copied from a committed step.
    own: ControllerState<N>,
    /// Steps evaluated in place: the committed one, and one evaluated after.
    slots: [Option<Step<N>>; 2],
    /// Whose memory is the controller's: a slot's, or `own`.
    committed: Option<usize>,
    /// The other slot ([`Kept::spare`]) holds a step evaluated since the
    /// last commit.
    evaluated: bool,
}

/// The slot an evaluation is written into.
pub(crate) struct Slot<'a, const N: usize> {
    step: &'a mut Option<Step<N>>,
    evaluated: &'a mut bool,
}

impl<'a, const N: usize> Slot<'a, N> {
    /// The evaluation, built here; it is the one [`Kept::commit_evaluated`]
    /// commits.
    #[inline(always)]
    pub fn put(self, step: Step<N>) -> &'a Step<N> {
        *self.evaluated = true;
        self.step.insert(step)
    }
}

impl<const N: usize> Kept<N> {
    pub fn new() -> Self {
        Self {
            own: None,
            slots: [None, None],
            committed: None,
            evaluated: false,
        }
    }

    /// The slot an evaluation goes into: not the committed one.
    fn spare(&self) -> usize {
        match self.committed {
            Some(0) => 1,
            _ => 0,
        }
    }

    /// The memory the next evaluation books from.
    #[inline(always)]
    pub fn memory(&self) -> Option<&Memory<N>> {
        match self.committed {
            Some(i) => self.slots[i].as_ref().map(|s| &s.memory),
            None => self.own.as_ref(),
        }
    }

    pub fn state(&self) -> ControllerState<N> {
        self.memory().copied()
    }

    /// The memory is `state` from now on (a restore, a reset, the commit of
    /// a step the caller holds); a step evaluated before is dropped.
    pub fn set(&mut self, state: ControllerState<N>) {
        self.own = state;
        self.committed = None;
        self.evaluated = false;
    }

    /// The memory, and the slot that is not the committed one, for the next
    /// evaluation. Until [`Slot::put`] no step is evaluated: one that fails
    /// leaves nothing to commit.
    #[inline(always)]
    pub fn memory_and_slot(&mut self) -> (Option<&Memory<N>>, Slot<'_, N>) {
        self.evaluated = false;
        let evaluated = &mut self.evaluated;
        let [a, b] = &mut self.slots;
        let (memory, step) = match self.committed {
            Some(0) => (a.as_ref().map(|s| &s.memory), b),
            Some(_) => (b.as_ref().map(|s| &s.memory), a),
            None => (self.own.as_ref(), a),
        };
        (memory, Slot { step, evaluated })
    }

    /// The step evaluated since the last commit is committed: its memory is
    /// the controller's. `None` (and nothing changes) when there is none.
    pub fn commit_evaluated(&mut self) -> Option<&Step<N>> {
        if !core::mem::take(&mut self.evaluated) {
            return None;
        }
        let i = self.spare();
        self.committed = Some(i);
        self.slots[i].as_ref()
    }
}
