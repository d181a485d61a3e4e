//! A space mouse through spacenavd, speaking the daemon's original socket protocol
//! natively (no C library): each event is eight little-endian i32, motion
//! `[0, tx, ty, tz, rx, ry, rz, period]` and button press or release
//! `[1 | 2, button, …]`. The socket is `$SPNAV_SOCKET` or `/var/run/spnav.sock`. With no
//! daemon it stays quiet and tries again now and then; when the daemon goes away it
//! reconnects.

use std::io::Read;
use std::os::unix::net::UnixStream;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// The daemon's default socket.
pub const DEFAULT_SOCKET: &str = "/var/run/spnav.sock";

/// A full-scale axis reading: spacenavd reports about ±350 at full deflection.
pub const FULL_SCALE: f32 = 350.0;

/// How often a missing daemon is looked for again.
const RETRY: Duration = Duration::from_millis(500);

/// One event from the daemon.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum SpnavEvent {
    /// The six axes (translations, then rotations, as the wire gives them) and the
    /// milliseconds since the last motion.
    Motion {
        /// tx, ty, tz, rx, ry, rz.
        axes: [i32; 6],
        /// Milliseconds since the last motion event.
        period_ms: i32,
    },
    /// A button went down (`pressed`) or up.
    Button {
        /// Its number.
        button: i32,
        /// Down or up.
        pressed: bool,
    },
}

/// Decodes one 32-byte event; `None` for a kind the protocol does not have (garbage).
#[must_use]
pub fn decode(bytes: &[u8; 32]) -> Option<SpnavEvent> {
    let word = |i: usize| {
        i32::from_le_bytes([
            bytes[4 * i],
            bytes[4 * i + 1],
            bytes[4 * i + 2],
            bytes[4 * i + 3],
        ])
    };
    match word(0) {
        0 => Some(SpnavEvent::Motion {
            axes: std::array::from_fn(|k| word(k + 1)),
            period_ms: word(7),
        }),
        k @ (1 | 2) => Some(SpnavEvent::Button {
            button: word(1),
            pressed: k == 1,
        }),
        _ => None,
    }
}

/// The socket to use: `$SPNAV_SOCKET`, else the daemon's default.
#[must_use]
pub fn socket_path() -> PathBuf {
    std::env::var_os("SPNAV_SOCKET").map_or_else(|| PathBuf::from(DEFAULT_SOCKET), PathBuf::from)
}

/// A connection to spacenavd that comes and goes with the daemon.
#[derive(Debug)]
pub struct Spacenav {
    path: PathBuf,
    stream: Option<UnixStream>,
    pending: Vec<u8>,
    last_try: Option<Instant>,
    /// Connections made so far (a reconnect counts again).
    pub connections: u32,
}

impl Spacenav {
    /// A client of the daemon at `path`; nothing is opened until [`Self::poll`].
    #[must_use]
    pub fn new(path: PathBuf) -> Self {
        Self {
            path,
            stream: None,
            pending: Vec::new(),
            last_try: None,
            connections: 0,
        }
    }

    /// The socket it reads.
    #[must_use]
    pub fn path(&self) -> &std::path::Path {
        &self.path
    }

    /// Whether the daemon is connected now.
    #[must_use]
    pub fn connected(&self) -> bool {
        self.stream.is_some()
    }

    /// The events that have arrived, without waiting; connects (or reconnects) first when
    /// it is time to look for the daemon again.
    pub fn poll(&mut self) -> Vec<SpnavEvent> {
        if self.stream.is_none() {
            let due = self.last_try.is_none_or(|t| t.elapsed() >= RETRY);
            if due {
                self.last_try = Some(Instant::now());
                if let Ok(s) = UnixStream::connect(&self.path)
                    && s.set_nonblocking(true).is_ok()
                {
                    self.stream = Some(s);
                    self.pending.clear();
                    self.connections += 1;
                }
            }
        }
        let mut events = Vec::new();
        let Some(stream) = &mut self.stream else {
            return events;
        };
        let mut buf = [0u8; 1024];
        loop {
            match stream.read(&mut buf) {
                // The daemon closed the socket: look for it again.
                Ok(0) => {
                    self.stream = None;
                    break;
                }
                Ok(n) => {
                    // Bounded: a flood of bytes cannot grow the buffer past a few events.
                    self.pending.extend_from_slice(&buf[..n]);
                    while self.pending.len() >= 32 {
                        let mut ev = [0u8; 32];
                        ev.copy_from_slice(&self.pending[..32]);
                        self.pending.drain(..32);
                        events.extend(decode(&ev));
                    }
                    if events.len() > 10_000 {
                        break;
                    }
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => break,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(_) => {
                    self.stream = None;
                    break;
                }
            }
        }
        events
    }
}

/// A motion's axes as fractions of full scale, −1..1.
#[must_use]
pub fn axes_of(raw: [i32; 6]) -> [f32; 6] {
    raw.map(|v| (v as f32 / FULL_SCALE).clamp(-1.0, 1.0))
}
