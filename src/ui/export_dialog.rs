//! The export dialog: format, size, frame rate and path, then a progress bar and a cancel
//! button while the export runs in the background.

use crate::state::{ExportFormat, ExportSettings};

/// What the dialog asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportAction {
    /// Start exporting.
    Start,
    /// Stop the running export.
    Cancel,
    /// Show the finished export's folder in the file manager.
    OpenFolder,
    /// Choose the folder to export into.
    Browse,
}

/// The dialog. `progress` is (done, total) while an export runs; `status` is the last
/// result or error, and whether it left a folder to open.
pub fn export_window(
    ctx: &egui::Context,
    settings: &mut ExportSettings,
    progress: Option<(usize, usize)>,
    (status, folder): (&str, bool),
) -> Option<ExportAction> {
    let mut action = None;
    let mut open = settings.open;
    egui::Window::new("Export animation")
        .open(&mut open)
        .resizable(false)
        .show(ctx, |ui| {
            let running = progress.is_some();
            ui.add_enabled_ui(!running, |ui| {
                ui.horizontal(|ui| {
                    for (f, name, ext, tip) in [
                        (ExportFormat::Gif, "GIF", "gif", "An animated GIF, one file"),
                        (
                            ExportFormat::Frames,
                            "PNG frames",
                            "",
                            "One PNG a frame in a folder, numbered from 00000",
                        ),
                        (
                            ExportFormat::Mp4,
                            "MP4 (ffmpeg)",
                            "mp4",
                            "An H.264 video, made by the ffmpeg program if it is installed",
                        ),
                    ] {
                        if ui
                            .selectable_label(settings.format == f, name)
                            .on_hover_text(tip)
                            .clicked()
                            && settings.format != f
                        {
                            settings.format = f;
                            let stem = std::path::Path::new(&settings.path)
                                .with_extension("")
                                .display()
                                .to_string();
                            settings.path = if ext.is_empty() {
                                stem
                            } else {
                                format!("{stem}.{ext}")
                            };
                        }
                    }
                });
                ui.horizontal(|ui| {
                    let label = ui.label(if settings.format == ExportFormat::Frames {
                        "output folder"
                    } else {
                        "output file"
                    });
                    ui.text_edit_singleline(&mut settings.path)
                        .labelled_by(label.id)
                        .on_hover_text(
                            "A relative path is taken from the Pictures folder (or home)",
                        );
                    if ui
                        .button("Browse…")
                        .on_hover_text("Choose the folder to export into; the name stays")
                        .clicked()
                    {
                        action = Some(ExportAction::Browse);
                    }
                });
                ui.horizontal(|ui| {
                    ui.add(
                        egui::DragValue::new(&mut settings.width)
                            .range(16..=7680)
                            .suffix(" px"),
                    )
                    .on_hover_text("Width of each frame, 16 to 7680 pixels (also F12's size)");
                    ui.label("×");
                    ui.add(
                        egui::DragValue::new(&mut settings.height)
                            .range(16..=4320)
                            .suffix(" px"),
                    )
                    .on_hover_text("Height of each frame, 16 to 4320 pixels");
                    ui.add(
                        egui::DragValue::new(&mut settings.fps)
                            .range(1.0..=120.0)
                            .suffix(" fps"),
                    )
                    .on_hover_text("Frames a second, 1 to 120");
                });
            });
            match progress {
                Some((done, total)) => {
                    let frac = if total == 0 {
                        0.0
                    } else {
                        done as f32 / total as f32
                    };
                    // Until the worker has counted the frames there is nothing to count.
                    let text = if total == 0 {
                        "preparing…".to_owned()
                    } else {
                        format!("frame {done} of {total} ({:.0}%)", frac * 100.0)
                    };
                    ui.add(egui::ProgressBar::new(frac).text(text));
                    if ui
                        .button("Cancel")
                        .on_hover_text("Stop after this frame: a GIF or MP4 is not written; PNG frames written stay")
                        .clicked()
                    {
                        action = Some(ExportAction::Cancel);
                    }
                }
                None => {
                    if ui
                        .button("Start export")
                        .on_hover_text("Render the animation at the playback settings, in the background")
                        .clicked()
                    {
                        action = Some(ExportAction::Start);
                    }
                }
            }
            if !status.is_empty() {
                ui.label(status);
            }
            if folder
                && ui
                    .button("Open folder")
                    .on_hover_text("Show the exported files in the file manager")
                    .clicked()
            {
                action = Some(ExportAction::OpenFolder);
            }
        });
    settings.open = open;
    action
}
