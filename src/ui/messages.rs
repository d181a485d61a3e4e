//! How messages look: a line marked and coloured by its level, the error toast by the
//! view, and the log window.

use crate::state::{Level, Message};

/// The level's colour in the current theme.
fn color(ui: &egui::Ui, level: Level) -> egui::Color32 {
    match level {
        Level::Info => ui.visuals().text_color(),
        Level::Warning => ui.visuals().warn_fg_color,
        Level::Error => ui.visuals().error_fg_color,
    }
}

/// The level's mark: a letter on its colour (the default fonts have no emoji).
fn mark(ui: &mut egui::Ui, level: Level) {
    let (letter, fill) = match level {
        Level::Info => ("i", ui.visuals().selection.bg_fill),
        Level::Warning => ("!", ui.visuals().warn_fg_color),
        Level::Error => ("×", ui.visuals().error_fg_color),
    };
    ui.label(
        egui::RichText::new(format!(" {letter} "))
            .strong()
            .color(egui::Color32::BLACK)
            .background_color(fill),
    );
}

/// A message marked and coloured by its level: errors in the theme's error colour,
/// warnings in its warning colour.
pub fn message_label(ui: &mut egui::Ui, m: &Message) -> egui::Response {
    marked(ui, m, egui::TextWrapMode::Wrap)
}

/// [`message_label`] on one line, for the status bar: a message longer than the room
/// left ends in "…", and the whole of it shows on hover (it was cut at the window's edge).
pub fn status_message(ui: &mut egui::Ui, m: &Message) -> egui::Response {
    marked(ui, m, egui::TextWrapMode::Truncate)
}

fn marked(ui: &mut egui::Ui, m: &Message, wrap: egui::TextWrapMode) -> egui::Response {
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        mark(ui, m.level);
        let text = egui::RichText::new(&m.text).color(color(ui, m.level));
        ui.add(egui::Label::new(text).wrap_mode(wrap))
    })
    .inner
}

/// An error by the view, at the top of `view`, until the user closes it (true) or a
/// later message replaces it. It keeps clear of `card` (an open element card), so that
/// the card's buttons stay in reach.
pub fn error_toast(
    ctx: &egui::Context,
    view: egui::Rect,
    card: Option<egui::Rect>,
    m: &Message,
) -> bool {
    let mut closed = false;
    let (pos, width) = toast_place(view, card);
    egui::Area::new(egui::Id::unique("error toast"))
        .order(egui::Order::Foreground)
        .fixed_pos(pos)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.set_width(width);
                ui.horizontal(|ui| {
                    mark(ui, m.level);
                    ui.add(
                        egui::Label::new(egui::RichText::new(&m.text).color(color(ui, m.level)))
                            .wrap(),
                    );
                });
                ui.horizontal(|ui| {
                    closed = ui
                        .button("Close")
                        .on_hover_text("Close this message (the message log keeps it)")
                        .clicked();
                });
            });
        });
    closed
}

/// Where the toast goes, and how wide it is: centred at the top of `view`; beside `card`
/// when it would cover it and there is room, else below it.
#[must_use]
pub fn toast_place(view: egui::Rect, card: Option<egui::Rect>) -> (egui::Pos2, f32) {
    const MARGIN: f32 = 12.0;
    const NARROWEST: f32 = 200.0;
    let width = (view.width() - 32.0).clamp(120.0, 560.0);
    let centred = egui::pos2(view.center().x - width / 2.0, view.top() + MARGIN);
    let Some(card) = card else {
        return (centred, width);
    };
    if centred.x >= card.right() + MARGIN {
        return (centred, width);
    }
    let beside = card.right() + MARGIN;
    let room = view.right() - MARGIN - beside;
    if room >= NARROWEST {
        (egui::pos2(beside, view.top() + MARGIN), room.min(width))
    } else {
        (egui::pos2(centred.x, card.bottom() + MARGIN), width)
    }
}

/// The message log, newest first.
pub fn messages_window<'a>(
    ctx: &egui::Context,
    open: &mut bool,
    log: impl DoubleEndedIterator<Item = &'a Message>,
) {
    egui::Window::new("Messages")
        .open(open)
        .default_size([520.0, 320.0])
        .show(ctx, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                let mut any = false;
                for m in log.rev() {
                    message_label(ui, m);
                    any = true;
                }
                if !any {
                    ui.weak("Nothing said yet.");
                }
            });
        });
}

/// The hint a first start shows on the view; true when the user dismissed it. It takes
/// the toasts' place at the top, clear of `card`: at the bottom it covered the object's
/// lower edges (the object is framed about the centre). The app shows no hint while a
/// toast is up.
pub fn first_start_hint(ctx: &egui::Context, view: egui::Rect, card: Option<egui::Rect>) -> bool {
    let mut dismissed = false;
    let (pos, width) = toast_place(view, card);
    egui::Area::new(egui::Id::unique("first start hint"))
        .order(egui::Order::Foreground)
        .fixed_pos(pos)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.set_width(width);
                ui.add(
                    egui::Label::new(
                        "Drag: turn in 3D. Shift-drag: turn in 4D (w). Space: spin. Click: \
                         what it is; Ctrl+click: bring it to the 4D eye. F1: every key.",
                    )
                    .wrap(),
                );
                dismissed = ui
                    .button("Got it")
                    .on_hover_text("Hide this hint (Help, F1, has it all)")
                    .clicked();
            });
        });
    dismissed
}

/// What the card of a picked element asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CardAction {
    /// Hide every cell of the picked cell's type.
    HideType,
    /// Hide every other type of cell.
    OnlyType,
    /// Show every cell again.
    ShowAll,
    /// Bring the element to the 4D eye.
    ToEye,
    /// Unfold the net from the picked cell.
    UnfoldHere,
    /// Hide the picked cell.
    HideCell,
    /// Highlight the picked cell, or stop highlighting it.
    Highlight,
    /// Copy the facts.
    Copy,
    /// Close the card.
    Close,
}

/// The card of a picked element at the view's top left: its facts, and for a cell what
/// can be done with its type. Also returns where it was drawn.
pub fn element_card(
    ctx: &egui::Context,
    view: egui::Rect,
    facts: &str,
    cell_type: Option<&str>,
) -> (Option<CardAction>, egui::Rect) {
    let mut out = None;
    // Middle, as windows are: the Messages or help window opened over it comes on top.
    let shown = egui::Area::new(egui::Id::unique("element card"))
        .order(egui::Order::Middle)
        .fixed_pos(view.left_top() + egui::vec2(12.0, 12.0))
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.set_max_width((view.width() * 0.5).clamp(200.0, 420.0));
                ui.add(egui::Label::new(facts).wrap());
                ui.weak(
                    "Coordinates: the shown object's own units, before the turn and before the \
                     view scales it to unit circumradius.",
                );
                ui.horizontal_wrapped(|ui| {
                    if ui
                        .button("To the eye")
                        .on_hover_text("The shortest turn that puts it on +w (Ctrl+click)")
                        .clicked()
                    {
                        out = Some(CardAction::ToEye);
                    }
                    if let Some(t) = cell_type {
                        if ui
                            .button("Highlight")
                            .on_hover_text("Draw this cell in gold, or no longer (several at once)")
                            .clicked()
                        {
                            out = Some(CardAction::Highlight);
                        }
                        if ui
                            .button("Hide it")
                            .on_hover_text("Hide this cell (Show all cells brings it back)")
                            .clicked()
                        {
                            out = Some(CardAction::HideCell);
                        }
                        if ui
                            .button("Hide its type")
                            .on_hover_text(format!("Hide every {t} (Style, Cells)"))
                            .clicked()
                        {
                            out = Some(CardAction::HideType);
                        }
                        if ui
                            .button("Only its type")
                            .on_hover_text(format!("Hide every cell that is not a {t}"))
                            .clicked()
                        {
                            out = Some(CardAction::OnlyType);
                        }
                        if ui
                            .button("Unfold from here")
                            .on_hover_text("Show the net with this cell as its root (Net)")
                            .clicked()
                        {
                            out = Some(CardAction::UnfoldHere);
                        }
                        if ui
                            .button("Show all cells")
                            .on_hover_text("Show every cell type again")
                            .clicked()
                        {
                            out = Some(CardAction::ShowAll);
                        }
                    }
                    if ui
                        .button("Copy")
                        .on_hover_text("Copy these facts")
                        .clicked()
                    {
                        out = Some(CardAction::Copy);
                    }
                    if ui
                        .button("Close")
                        .on_hover_text("Close this card")
                        .clicked()
                    {
                        out = Some(CardAction::Close);
                    }
                });
            });
        });
    (out, shown.response.rect)
}
