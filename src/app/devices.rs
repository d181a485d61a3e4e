//! Input devices in the window: the space mouse and gamepads turn the view as a drag
//! does, one undo step a continuous motion (playback pauses, as for a drag). The space
//! mouse's buttons add a key, undo, go home and switch between six and three axes; a
//! gamepad's buttons do what the mapping binds them to.

use std::time::{Duration, Instant};

use super::ViewerApp;
use crate::control::{DeviceMode, PadAction, PadSource, Pads, device_step, plane_rates};
use crate::files::gamepad::GilrsPads;
use crate::files::spacenav::{self, Spacenav, SpnavEvent};

/// A motion this long after the last is a new one (a new undo step).
const MOTION_GAP: Duration = Duration::from_millis(300);

/// The devices' connections and the motion in progress.
#[derive(Debug)]
pub(super) struct Devices {
    mouse: Spacenav,
    last_motion: Option<Instant>,
    /// The gamepads' source, opened at the first frame (it needs the context to wake it).
    pads: Option<Box<dyn PadSource>>,
    pad_state: Pads,
    /// Whether the pads pushed an axis last frame (a new push is a new undo step).
    pad_moving: bool,
}

impl Default for Devices {
    fn default() -> Self {
        Self {
            mouse: Spacenav::new(spacenav::socket_path()),
            last_motion: None,
            pads: None,
            pad_state: Pads::default(),
            pad_moving: false,
        }
    }
}

impl ViewerApp {
    /// Reads the space mouse from spacenavd at `path` instead of the usual socket (tests
    /// serve a stand-in daemon there).
    pub fn set_spacenav_socket(&mut self, path: std::path::PathBuf) {
        self.devices.mouse = Spacenav::new(path);
        self.devices.last_motion = None;
    }

    /// Reads gamepads from `source` instead of gilrs (tests script one).
    pub fn set_pad_source(&mut self, source: Box<dyn PadSource>) {
        self.devices.pads = Some(source);
        self.devices.pad_state = Pads::default();
    }

    /// Reads the devices and turns the view; asks for the next frame while one is
    /// connected, so its events are read as they come.
    pub(super) fn poll_devices(&mut self, ctx: &egui::Context) {
        let events = self.devices.mouse.poll();
        let connected = self.devices.mouse.connected();
        self.edits.devices_seen |= connected
            || !matches!(
                self.devices.mouse.absent(),
                spacenav::Absent::NoDaemon | spacenav::Absent::NotTried
            );
        self.edits.device_status = match self.devices.mouse.absent() {
            _ if connected => "space mouse: connected (spacenavd)".into(),
            spacenav::Absent::NoDaemon | spacenav::Absent::NotTried => {
                "space mouse: no spacenavd running".into()
            }
            why => format!(
                "space mouse: spacenavd at {}: {why}",
                self.devices.mouse.path().display()
            ),
        };
        if self.devices.mouse.trying() && self.devices.mouse.absent() != &spacenav::Absent::NoAnswer
        {
            // The attempt's answer is read on a later frame: ask for one.
            ctx.request_repaint_after(Duration::from_millis(100));
        }
        for e in events {
            match e {
                SpnavEvent::Motion { axes, period_ms } => {
                    let axes = spacenav::axes_of(axes);
                    self.edits.device_axes = axes;
                    let settings = &self.state.controls.device;
                    let rates = plane_rates(axes, settings);
                    if rates.iter().all(|r| *r == 0.0) {
                        continue;
                    }
                    let fresh = self
                        .devices
                        .last_motion
                        .is_none_or(|t| t.elapsed() > MOTION_GAP);
                    if fresh {
                        self.controls.record(&self.state);
                    }
                    self.devices.last_motion = Some(Instant::now());
                    let dt = f64::from(period_ms.clamp(0, 100)) / 1000.0;
                    self.state.turn(device_step(rates, dt));
                }
                SpnavEvent::Button {
                    button,
                    pressed: true,
                } => self.device_button(button),
                SpnavEvent::Button { .. } => {}
            }
        }
        self.poll_pads(ctx);
        if connected {
            ctx.request_repaint_after(Duration::from_millis(16));
        } else if self.devices.mouse.connections == 0 && self.devices.mouse.path().exists() {
            // A daemon's socket is there but did not answer yet: look again shortly.
            ctx.request_repaint_after(Duration::from_millis(500));
        }
    }

    /// Reads the gamepads: their buttons act at once, their axes turn the view by this
    /// frame's time for as long as they are held.
    fn poll_pads(&mut self, ctx: &egui::Context) {
        let pads = self.devices.pads.get_or_insert_with(|| {
            let ctx = ctx.clone();
            Box::new(GilrsPads::open(Some(Box::new(move || {
                ctx.request_repaint()
            }))))
        });
        let events = pads.poll();
        let names = pads.pads();
        self.edits.devices_seen |= !names.is_empty();
        self.edits.pad_status = match (pads.unavailable(), names.is_empty()) {
            (Some(why), _) => why,
            (None, true) => "gamepads: none plugged in".into(),
            (None, false) => format!("gamepads: {}", names.join(", ")),
        };
        let mapping = self.state.controls.device.pad;
        for (id, e) in events {
            if let Some(action) = self.devices.pad_state.apply(id, e, &mapping) {
                self.pad_action(action);
            }
        }
        let axes = self.devices.pad_state.axes6(&mapping);
        self.edits.pad_axes = axes;
        let rates = plane_rates(axes, &self.state.controls.device);
        let moving = rates.iter().any(|r| *r != 0.0);
        if moving {
            if !self.devices.pad_moving {
                self.controls.record(&self.state);
            }
            let dt = f64::from(ctx.input(|i| i.stable_dt)).clamp(0.0, 0.1);
            self.state.turn(device_step(rates, dt));
            ctx.request_repaint();
        }
        self.devices.pad_moving = moving;
    }

    fn pad_action(&mut self, action: PadAction) {
        match action {
            PadAction::AddKey => self.device_button(0),
            PadAction::Undo => self.device_button(1),
            PadAction::Home => self.device_button(2),
            PadAction::ToggleMode => self.device_button(3),
            PadAction::Play => self.dispatch(
                crate::ui::Action::Timeline(crate::ui::TimelineAction::TogglePlay),
                false,
            ),
        }
    }

    /// Button 0 adds a key, 1 undoes, 2 goes home, 3 switches six axes and three.
    fn device_button(&mut self, button: i32) {
        match button {
            // The same actions as the keys and the toolbar, through the one dispatcher.
            0 => self.dispatch(
                crate::ui::Action::Timeline(crate::ui::TimelineAction::AddKey),
                false,
            ),
            1 => self.dispatch(crate::ui::Action::Undo, false),
            2 => self.dispatch(crate::ui::Action::Home, false),
            3 => {
                let d = &mut self.state.controls.device;
                d.mode = match d.mode {
                    DeviceMode::ThreeDof => DeviceMode::SixDof,
                    _ => DeviceMode::ThreeDof,
                };
            }
            _ => {}
        }
    }
}
