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
                    for (f, name, ext) in [
                        (ExportFormat::Gif, "GIF", "gif"),
                        (ExportFormat::Frames, "PNG frames", ""),
                        (ExportFormat::Mp4, "MP4 (ffmpeg)", "mp4"),
                    ] {
                        if ui.selectable_label(settings.format == f, name).clicked()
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
                });
                ui.horizontal(|ui| {
                    ui.add(
                        egui::DragValue::new(&mut settings.width)
                            .range(16..=7680)
                            .suffix(" px"),
                    );
                    ui.label("×");
                    ui.add(
                        egui::DragValue::new(&mut settings.height)
                            .range(16..=4320)
                            .suffix(" px"),
                    );
                    ui.add(
                        egui::DragValue::new(&mut settings.fps)
                            .range(1.0..=120.0)
                            .suffix(" fps"),
                    );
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
                    if ui.button("Cancel").clicked() {
                        action = Some(ExportAction::Cancel);
                    }
                }
                None => {
                    if ui.button("Start export").clicked() {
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
