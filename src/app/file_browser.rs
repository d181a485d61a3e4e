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
    /// List every file, not only known extensions (Geomview's files often have none).
    all_files: bool,
}

impl Default for FileBrowser {
    fn default() -> Self {
        let dir = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let mut b = Self {
            open: false,
            dir,
            entries: Vec::new(),
            error: String::new(),
            all_files: false,
        };
        b.refresh();
        b
    }
}

impl FileBrowser {
    fn refresh(&mut self) {
        self.entries.clear();
        match std::fs::read_dir(&self.dir) {
            Ok(rd) => {
                for e in rd.flatten() {
                    let name = e.file_name().to_string_lossy().into_owned();
                    let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
                    // Meshes, and scenes and animations (JSON).
                    let wanted = crate::mesh::has_mesh_extension(&name)
                        || Path::new(&name)
                            .extension()
                            .is_some_and(|x| x.eq_ignore_ascii_case("json"));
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
            .default_size([420.0, 360.0])
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    if ui.button("Up").clicked() {
                        go_to = self.dir.parent().map(Path::to_path_buf);
                    }
                    ui.monospace(self.dir.display().to_string());
                });
                ui.weak(
                    "Mesh files (4OFF, OFF, MESH, SKEL, LIST, FRAMES, …) open as the mesh; \
                     .json files as a scene or an animation.",
                );
                if ui.checkbox(&mut self.all_files, "all files").changed() {
                    go_to = Some(self.dir.clone());
                }
                if !self.error.is_empty() {
                    ui.colored_label(egui::Color32::LIGHT_RED, &self.error);
                }
                egui::ScrollArea::vertical().show(ui, |ui| {
                    for (name, is_dir) in &self.entries {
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
