//! A small file browser window for opening meshes and scenes. Written here rather than
//! taken from a crate: egui-file-dialog needs egui 0.36 and rfd needs a desktop portal or
//! GTK, neither of which an Xvfb machine has; this one is plain egui and works anywhere.

use std::path::{Path, PathBuf};

/// The browser's state: where it is, and what it lists.
#[derive(Debug)]
pub struct FileBrowser {
    /// Open or closed.
    pub open: bool,
    dir: PathBuf,
    entries: Vec<(String, bool)>,
    error: String,
    /// List every file, not only known extensions and mesh headers.
    all_files: bool,
    /// The path box: a folder to go to or a file to open.
    typed: String,
    /// Only names containing this (any case).
    filter: String,
}

/// Extensionless files whose first bytes are read, at most, per folder: a huge folder
/// must not stall the window.
const MAX_SNIFFED: usize = 400;

/// Bytes read to tell a mesh file by its header.
const HEAD_BYTES: usize = 256;

impl Default for FileBrowser {
    fn default() -> Self {
        let dir = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let mut b = Self {
            open: false,
            dir,
            entries: Vec::new(),
            error: String::new(),
            all_files: false,
            typed: String::new(),
            filter: String::new(),
        };
        b.refresh();
        b
    }
}

impl FileBrowser {
    fn refresh(&mut self) {
        self.entries.clear();
        self.typed = self.dir.display().to_string();
        let mut sniffed = 0;
        match std::fs::read_dir(&self.dir) {
            Ok(rd) => {
                for e in rd.flatten() {
                    let name = e.file_name().to_string_lossy().into_owned();
                    let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
                    // Meshes (by extension, or by header when there is none: Geomview's
                    // files), and scenes and animations (JSON).
                    let no_extension = Path::new(&name).extension().is_none();
                    let wanted = crate::mesh::has_mesh_extension(&name)
                        || Path::new(&name)
                            .extension()
                            .is_some_and(|x| x.eq_ignore_ascii_case("json"))
                        || (!is_dir && no_extension && sniffed < MAX_SNIFFED && {
                            sniffed += 1;
                            crate::files::file_head(&e.path(), HEAD_BYTES)
                                .is_some_and(|h| crate::mesh::looks_like_mesh_header(&h))
                        });
                    if (is_dir || wanted || self.all_files) && !name.starts_with('.') {
                        self.entries.push((name, is_dir));
                    }
                }
                self.entries
                    .sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
                self.error.clear();
            }
            Err(e) => self.error = format!("cannot list {}: {e}", self.dir.display()),
        }
    }

    /// Draws the window; returns the file the user picked.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<PathBuf> {
        let mut picked = None;
        let mut open = self.open;
        let mut go_to = None;
        egui::Window::new("Open a mesh or scene")
            .open(&mut open)
            // One size whatever the folder: the window must not jump as you browse.
            .fixed_size([480.0, 380.0])
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    if ui.button("Up").on_hover_text("The parent folder").clicked() {
                        go_to = self.dir.parent().map(Path::to_path_buf);
                    }
                    let r = ui
                        .add(egui::TextEdit::singleline(&mut self.typed).desired_width(400.0))
                        .on_hover_text("A folder to go to or a file to open; Enter goes");
                    if r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                        let p = PathBuf::from(self.typed.trim());
                        if p.is_dir() {
                            go_to = Some(p);
                        } else if p.is_file() {
                            picked = Some(p);
                        } else {
                            self.error = format!("no such file or folder: {}", p.display());
                        }
                    }
                });
                ui.horizontal(|ui| {
                    let l = ui.label("Filter");
                    ui.add(egui::TextEdit::singleline(&mut self.filter).desired_width(160.0))
                        .labelled_by(l.id)
                        .on_hover_text("Only names containing this, in any case");
                    if ui
                        .checkbox(&mut self.all_files, "all files")
                        .on_hover_text("Every file, not only meshes, scenes and animations")
                        .changed()
                    {
                        go_to = Some(self.dir.clone());
                    }
                });
                ui.weak(
                    "Mesh files (4OFF, OFF, MESH, SKEL, LIST, FRAMES, …, also without an \
                     extension) open as the mesh; .json files as a scene or an animation.",
                );
                if !self.error.is_empty() {
                    ui.colored_label(egui::Color32::LIGHT_RED, &self.error);
                }
                // A solid scroll bar beside the names, not floating over them.
                ui.style_mut().spacing.scroll = egui::style::ScrollStyle::solid();
                let filter = self.filter.to_lowercase();
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        for (name, is_dir) in &self.entries {
                            if !filter.is_empty() && !name.to_lowercase().contains(&filter) {
                                continue;
                            }
                            let label = if *is_dir {
                                format!("{name}/")
                            } else {
                                name.clone()
                            };
                            if ui.selectable_label(false, label).clicked() {
                                let path = self.dir.join(name);
                                if *is_dir {
                                    go_to = Some(path)
                                } else {
                                    picked = Some(path)
                                }
                            }
                        }
                    });
            });
        if let Some(d) = go_to {
            self.dir = d;
            self.refresh();
        }
        self.open = open && picked.is_none();
        picked
    }
}
