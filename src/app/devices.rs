//! Input devices in the window: the space mouse turns the view as a drag does, one undo
//! step a continuous motion (playback pauses, as for a drag), and its buttons add a key,
//! undo, go home and switch between six and three axes.

use std::time::{Duration, Instant};

use super::ViewerApp;
use crate::control::{DeviceMode, device_step, plane_rates};
use crate::files::spacenav::{self, Spacenav, SpnavEvent};

/// A motion this long after the last is a new one (a new undo step).
const MOTION_GAP: Duration = Duration::from_millis(300);

/// The devices' connections and the motion in progress.
#[derive(Debug)]
pub(super) struct Devices {
    mouse: Spacenav,
    last_motion: Option<Instant>,
}

impl Default for Devices {
    fn default() -> Self {
        Self {
            mouse: Spacenav::new(spacenav::socket_path()),
            last_motion: None,
        }
    }
}

impl ViewerApp {
    /// Reads the space mouse from spacenavd at `path` instead of the usual socket (tests
    /// serve a stand-in daemon there).
    pub fn set_spacenav_socket(&mut self, path: std::path::PathBuf) {
        self.devices = Devices {
            mouse: Spacenav::new(path),
            last_motion: None,
        };
    }

    /// Reads the devices and turns the view; asks for the next frame while one is
    /// connected, so its events are read as they come.
    pub(super) fn poll_devices(&mut self, ctx: &egui::Context) {
        let events = self.devices.mouse.poll();
        let connected = self.devices.mouse.connected();
        self.edits.device_status = if connected {
            "space mouse: connected (spacenavd)".into()
        } else {
            "space mouse: no spacenavd running".into()
        };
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
        if connected {
            ctx.request_repaint_after(Duration::from_millis(16));
        } else if self.devices.mouse.connections == 0 && self.devices.mouse.path().exists() {
            // A daemon's socket is there but did not answer yet: look again shortly.
            ctx.request_repaint_after(Duration::from_millis(500));
        }
    }

    /// Button 0 adds a key, 1 undoes, 2 goes home, 3 switches six axes and three.
    fn device_button(&mut self, button: i32) {
        match button {
            0 => self.act_timeline(crate::ui::TimelineAction::AddKey),
            1 => self.controls.undo(&mut self.state),
            2 => {
                self.controls.home(&mut self.state);
                self.framer.requested = true;
            }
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
