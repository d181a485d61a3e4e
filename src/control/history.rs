//! Undo and redo: a bounded list of snapshots.

/// Undo/redo of snapshots of type `T`. Push a snapshot before each change; undo returns
/// the previous one and keeps the current one for redo.
#[derive(Clone, Debug, PartialEq)]
pub struct History<T> {
    undo: Vec<T>,
    redo: Vec<T>,
    limit: usize,
}

impl<T: Clone + PartialEq> History<T> {
    /// At most `limit` undo steps are kept.
    #[must_use]
    pub fn new(limit: usize) -> Self {
        Self {
            undo: Vec::new(),
            redo: Vec::new(),
            limit: limit.max(1),
        }
    }

    /// Records `before`, the state just before a change. A new change clears redo. A
    /// snapshot equal to the last one is not recorded twice.
    pub fn record(&mut self, before: T) {
        if self.undo.last() != Some(&before) {
            self.undo.push(before);
            if self.undo.len() > self.limit {
                self.undo.remove(0);
            }
        }
        self.redo.clear();
    }

    /// The state to go back to, given the `current` one (kept for redo).
    pub fn undo(&mut self, current: T) -> Option<T> {
        let prev = self.undo.pop()?;
        self.redo.push(current);
        Some(prev)
    }

    /// The state to go forward to, given the `current` one (kept for undo).
    pub fn redo(&mut self, current: T) -> Option<T> {
        let next = self.redo.pop()?;
        self.undo.push(current);
        Some(next)
    }

    /// Drops the undo and redo steps `keep` refuses (steps that no longer apply: another
    /// mesh's cell marks), keeping the others in order.
    pub fn retain(&mut self, mut keep: impl FnMut(&T) -> bool) {
        self.undo.retain(&mut keep);
        self.redo.retain(keep);
    }

    /// What [`Self::undo`] would return.
    #[must_use]
    pub fn peek_undo(&self) -> Option<&T> {
        self.undo.last()
    }

    /// What [`Self::redo`] would return.
    #[must_use]
    pub fn peek_redo(&self) -> Option<&T> {
        self.redo.last()
    }

    /// Steps available to undo and redo.
    #[must_use]
    pub fn depth(&self) -> (usize, usize) {
        (self.undo.len(), self.redo.len())
    }
}
