//! A small file browser window for opening meshes and scenes, and for choosing the
//! export folder. Written here rather than
//! taken from a crate: egui-file-dialog needs egui 0.36 and rfd needs a desktop portal or
//! GTK, neither of which an Xvfb machine has; this one is plain egui and works anywhere.

use std::path::{Path, PathBuf};

/// What the browser is choosing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Purpose {
    /// A mesh, scene or animation file to open.
    #[default]
    Open,
    /// The folder an export goes to.
    ExportFolder,
}

/// What the user chose.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Picked {
    /// A file to open.
    File(PathBuf),
    /// The folder for exports.
    ExportFolder(PathBuf),
}

/// The browser's state: where it is, and what it lists.
#[derive(Debug)]
pub struct FileBrowser {
    /// Open or closed.
    pub open: bool,
    purpose: Purpose,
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
        // The home folder, not the process's working folder (a desktop launcher's is `/`).
        let dir = std::env::var_os("HOME")
            .map(PathBuf::from)
            .filter(|h| h.is_dir())
            .or_else(|| std::env::current_dir().ok())
            .unwrap_or_else(|| PathBuf::from("/"));
        let mut b = Self {
            open: false,
            purpose: Purpose::Open,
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
    /// Opens the window to choose for `purpose`, in `dir` when it is a folder.
    pub fn open_for(&mut self, purpose: Purpose, dir: Option<&Path>) {
        self.purpose = purpose;
        self.open = true;
        if let Some(d) = dir.filter(|d| d.is_dir()) {
            self.dir = d.to_path_buf();
        }
        self.refresh();
    }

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
                    let shown = match self.purpose {
                        Purpose::Open => is_dir || wanted || self.all_files,
                        Purpose::ExportFolder => is_dir,
                    };
                    if shown && !name.starts_with('.') {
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

    /// Draws the window; returns what the user picked.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<Picked> {
        let mut picked = None;
        let mut open = self.open;
        let mut go_to = None;
        let title = match self.purpose {
            Purpose::Open => "Open a mesh or scene",
            Purpose::ExportFolder => "Choose the export folder",
        };
        egui::Window::new(title)
            .open(&mut open)
            // It does not jump as you browse, and the list grows with the window.
            .default_size([480.0, 380.0])
            .resizable(true)
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    if ui.button("Up").on_hover_text("The parent folder").clicked() {
                        go_to = self.dir.parent().map(Path::to_path_buf);
                    }
                    self.path_box(ui, &mut go_to, &mut picked);
                });
                match self.purpose {
                    Purpose::Open => self.filters(ui, &mut go_to),
                    Purpose::ExportFolder => {
                        if ui
                            .button("Use this folder")
                            .on_hover_text(format!("Export into {}", self.dir.display()))
                            .clicked()
                        {
                            picked = Some(Picked::ExportFolder(self.dir.clone()));
                        }
                    }
                }
                if !self.error.is_empty() {
                    ui.colored_label(ui.visuals().error_fg_color, &self.error);
                }
                self.listing(ui, &mut go_to, &mut picked);
            });
        if let Some(d) = go_to {
            // Another folder: the filter was for the names of this one.
            self.filter.clear();
            self.dir = d;
            self.refresh();
        }
        self.open = open && picked.is_none();
        picked
    }

    /// The path box: Enter goes to a folder or opens a file, Tab completes the name.
    fn path_box(
        &mut self,
        ui: &mut egui::Ui,
        go_to: &mut Option<PathBuf>,
        picked: &mut Option<Picked>,
    ) {
        let r = egui::TextEdit::singleline(&mut self.typed)
            .desired_width(400.0)
            // Tab stays here, to complete, instead of moving on to the next widget.
            .lock_focus(true)
            .show(ui);
        let response = r
            .response
            .response
            .clone()
            .on_hover_text("A folder to go to or a file to open: Enter goes, Tab completes");
        if response.has_focus() && ui.input(|i| i.key_pressed(egui::Key::Tab)) {
            match crate::files::complete_path(&self.typed) {
                Some(done) => {
                    self.typed = done;
                    let mut state = r.state;
                    let end = egui::text::CCursor::new(self.typed.chars().count());
                    state
                        .cursor
                        .set_char_range(Some(egui::text::CCursorRange::one(end)));
                    state.store(ui.ctx(), response.id);
                    self.error.clear();
                }
                None => self.error = format!("nothing starts with {}", self.typed.trim()),
            }
        }
        if response.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
            let p = PathBuf::from(self.typed.trim());
            if p.is_file() && self.purpose == Purpose::Open {
                *picked = Some(Picked::File(p));
                return;
            }
            // The browser stays open: so does the box's hold on the keyboard, so the next
            // keys typed go on into it (they lost it after Enter before).
            response.request_focus();
            if p.is_dir() {
                *go_to = Some(p);
            } else {
                self.error = if p.is_file() {
                    format!("not a folder: {}", p.display())
                } else if p.exists() {
                    // A device, a socket, a pipe: there, but nothing to read or go to.
                    format!(
                        "{} is neither a folder nor a regular file (only regular files are read)",
                        p.display()
                    )
                } else if self.purpose == Purpose::Open {
                    format!("no such file or folder: {}", p.display())
                } else {
                    format!("no such folder: {}", p.display())
                };
            }
        }
    }

    /// The name filter and the "all files" switch.
    fn filters(&mut self, ui: &mut egui::Ui, go_to: &mut Option<PathBuf>) {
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
                *go_to = Some(self.dir.clone());
            }
        });
        ui.weak(
            "Mesh files (4OFF, OFF, MESH, SKEL, LIST, FRAMES, …, also without an extension) \
             open as the mesh; .json files as a scene or an animation.",
        );
    }

    /// The folder's entries, folders first, under a solid scroll bar.
    fn listing(&self, ui: &mut egui::Ui, go_to: &mut Option<PathBuf>, picked: &mut Option<Picked>) {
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
                    let (label, tip) = if *is_dir {
                        (format!("{name}/"), format!("Go into {name}"))
                    } else {
                        (name.clone(), format!("Open {name}"))
                    };
                    if ui
                        .selectable_label(false, label)
                        .on_hover_text(tip)
                        .clicked()
                    {
                        let path = self.dir.join(name);
                        if *is_dir {
                            *go_to = Some(path);
                        } else {
                            *picked = Some(Picked::File(path));
                        }
                    }
                }
            });
    }
}
