//! The cells the user marked (hidden or highlighted, by number): marking from the card,
//! the marks the view draws, and clearing them when another mesh opens.

use super::ViewerApp;
use crate::state::Message;

impl ViewerApp {
    /// Marks name cells by their numbers, so on another mesh they would mark unrelated
    /// cells. Unless they came with the mesh just opened, they are cleared; returns the
    /// words for it.
    pub(super) fn clear_marks_of_another_mesh(&mut self) -> Option<String> {
        let came_with = self.pointing.marks_for.take();
        let marks = &mut self.state.view.style.marks;
        if !marks.any() || came_with.as_ref() == Some(self.open.source()) {
            return None;
        }
        let (hidden, lit) = (marks.hidden.len(), marks.highlighted.len());
        *marks = crate::scene::CellMarks::default();
        // Their undo steps go too: Ctrl+Z would put them back on this mesh's cells.
        self.controls
            .history
            .retain(|step| !matches!(step, super::UndoStep::Cells(_)));
        let mut what = Vec::new();
        if hidden > 0 {
            what.push(format!("{hidden} hidden"));
        }
        if lit > 0 {
            what.push(format!("{lit} highlighted"));
        }
        Some(format!(
            "The last mesh's marks ({}) are cleared: their numbers name other cells here.",
            what.join(", ")
        ))
    }

    /// Hides the picked cell (`hide`), or toggles its highlight; says so.
    pub(super) fn mark_cell(&mut self, e: crate::scene::pick::Element, hide: bool) {
        let crate::scene::pick::Element::Cell(i) = e else {
            return;
        };
        let Ok(cell) = u32::try_from(i) else {
            return;
        };
        let marks = &mut self.state.view.style.marks;
        let said = if hide {
            if !marks.hidden.contains(&cell) {
                marks.hidden.push(cell);
            }
            self.pointing.picked = None;
            format!(
                "Cell {i} hidden ({} hidden; the card's Show all cells, or Style's Clear marks, \
                 brings them back).",
                marks.hidden.len()
            )
        } else if crate::scene::CellMarks::toggle(&mut marks.highlighted, cell) {
            format!(
                "Cell {i} highlighted ({} highlighted).",
                marks.highlighted.len()
            )
        } else {
            format!("Cell {i} no longer highlighted.")
        };
        self.messages.say(Message::info(said));
    }

    /// The marks the view draws: the style's, and the picked cell highlighted while its card
    /// is open.
    pub(super) fn shown_marks(&self) -> crate::scene::CellMarks {
        let mut marks = self.state.view.style.marks.clone();
        if let Some(c) = self
            .pointing
            .picked_cell()
            .filter(|c| !marks.highlighted.contains(c))
        {
            marks.highlighted.push(c);
        }
        marks
    }
}
