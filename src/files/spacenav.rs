//! A space mouse through spacenavd, speaking the daemon's original socket protocol
//! natively (no C library): each event is eight little-endian i32, motion
//! `[0, tx, ty, tz, rx, ry, rz, period]` and button press or release
//! `[1 | 2, button, …]`. The socket is `$SPNAV_SOCKET` or `/var/run/spnav.sock`. With no
//! daemon it stays quiet and tries again now and then; when the daemon goes away it
//! reconnects.
//!
//! Nothing here waits: `connect` to a socket whose listener never accepts blocks for ever
//! once its backlog is full, and std has no non-blocking connect for Unix sockets, so each
//! attempt runs on a thread of its own and is given [`CONNECT_DEADLINE`]. A stuck attempt
//! is never repeated while it hangs, so at most one thread is ever stuck.

use std::io::Read;
use std::os::unix::net::UnixStream;
use std::path::PathBuf;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// The daemon's default socket.
pub const DEFAULT_SOCKET: &str = "/var/run/spnav.sock";

/// A full-scale axis reading: spacenavd reports about ±350 at full deflection.
pub const FULL_SCALE: f32 = 350.0;

/// How often a missing daemon is looked for again.
const RETRY: Duration = Duration::from_millis(500);

/// How long a connection attempt may take before the daemon is said not to answer.
pub const CONNECT_DEADLINE: Duration = Duration::from_secs(1);

/// Why there is no connection, in words for the user.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Absent {
    /// Not looked for yet.
    NotTried,
    /// Nothing listens there (no such socket, or the connection was refused).
    NoDaemon,
    /// The path is not a socket: a regular file, a folder, … (in words).
    NotASocket(&'static str),
    /// `$SPNAV_SOCKET` is set but empty.
    EmptyPath,
    /// Something listens but did not accept within [`CONNECT_DEADLINE`].
    NoAnswer,
    /// Another error, as the system gave it.
    Failed(String),
}

impl std::fmt::Display for Absent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotTried => write!(f, "not looked for yet"),
            Self::NoDaemon => write!(f, "no daemon answers"),
            Self::NotASocket(kind) => write!(f, "it is {kind}, not a socket"),
            Self::EmptyPath => write!(
                f,
                "SPNAV_SOCKET is set but empty; unset it or name the socket"
            ),
            Self::NoAnswer => write!(
                f,
                "something listens there but did not accept within {} s",
                CONNECT_DEADLINE.as_secs_f64()
            ),
            Self::Failed(e) => write!(f, "cannot connect: {e}"),
        }
    }
}

/// An attempt running on its own thread.
#[derive(Debug)]
struct Attempt {
    started: Instant,
    result: mpsc::Receiver<std::io::Result<UnixStream>>,
}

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
    attempt: Option<Attempt>,
    absent: Absent,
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
            attempt: None,
            absent: Absent::NotTried,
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

    /// Why it is not connected (meaningless while [`Self::connected`]).
    #[must_use]
    pub fn absent(&self) -> &Absent {
        &self.absent
    }

    /// Whether a connection attempt is still running.
    #[must_use]
    pub fn trying(&self) -> bool {
        self.attempt.is_some()
    }

    /// Looks for the daemon when it is time, without waiting for it.
    fn look(&mut self) {
        if let Some(a) = &self.attempt {
            match a.result.try_recv() {
                Ok(Ok(s)) if s.set_nonblocking(true).is_ok() => {
                    self.stream = Some(s);
                    self.pending.clear();
                    self.connections += 1;
                    self.attempt = None;
                }
                Ok(Ok(_)) => {
                    self.absent = Absent::Failed("cannot make the socket non-blocking".into());
                    self.attempt = None;
                }
                Ok(Err(e)) => {
                    self.absent = absent_for(&e);
                    self.attempt = None;
                }
                Err(mpsc::TryRecvError::Empty) => {
                    if a.started.elapsed() >= CONNECT_DEADLINE {
                        self.absent = Absent::NoAnswer;
                    }
                }
                Err(mpsc::TryRecvError::Disconnected) => {
                    self.absent = Absent::Failed("the connecting thread stopped".into());
                    self.attempt = None;
                }
            }
            return;
        }
        if self.stream.is_some() || self.last_try.is_some_and(|t| t.elapsed() < RETRY) {
            return;
        }
        self.last_try = Some(Instant::now());
        if self.path.as_os_str().is_empty() {
            self.absent = Absent::EmptyPath;
            return;
        }
        if let Some(kind) = not_a_socket(&self.path) {
            self.absent = Absent::NotASocket(kind);
            return;
        }
        let (tx, rx) = mpsc::channel();
        let path = self.path.clone();
        let spawned = std::thread::Builder::new()
            .name("spacenav-connect".into())
            .spawn(move || {
                let _ = tx.send(UnixStream::connect(&path));
            });
        match spawned {
            Ok(_) => {
                self.attempt = Some(Attempt {
                    started: Instant::now(),
                    result: rx,
                });
            }
            Err(e) => self.absent = Absent::Failed(e.to_string()),
        }
    }

    /// Looks for the daemon and waits at most [`CONNECT_DEADLINE`] for the answer (the
    /// CLI's one-shot report).
    pub fn connect_within_deadline(&mut self) {
        let start = Instant::now();
        self.look();
        while self.attempt.is_some() && start.elapsed() < CONNECT_DEADLINE {
            std::thread::sleep(Duration::from_millis(5));
            self.look();
        }
        if self.attempt.is_some() {
            self.absent = Absent::NoAnswer;
        }
    }

    /// The events that have arrived, without waiting; connects (or reconnects) first when
    /// it is time to look for the daemon again.
    pub fn poll(&mut self) -> Vec<SpnavEvent> {
        if self.stream.is_none() {
            self.look();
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
                    self.absent = Absent::NoDaemon;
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
                Err(e) => {
                    self.stream = None;
                    self.absent = absent_for(&e);
                    break;
                }
            }
        }
        events
    }
}

/// What a failed connect means.
fn absent_for(e: &std::io::Error) -> Absent {
    use std::io::ErrorKind as K;
    match e.kind() {
        K::NotFound | K::ConnectionRefused => Absent::NoDaemon,
        _ => Absent::Failed(e.to_string()),
    }
}

/// The kind of a path that exists and is not a socket, in words.
fn not_a_socket(path: &std::path::Path) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let meta = std::fs::metadata(path).ok()?;
    let t = meta.file_type();
    if t.is_socket() {
        None
    } else if t.is_dir() {
        Some("a folder")
    } else if t.is_file() {
        Some("a regular file")
    } else if t.is_fifo() {
        Some("a FIFO (named pipe)")
    } else {
        Some("a device")
    }
}

/// A motion's axes as fractions of full scale, −1..1.
#[must_use]
pub fn axes_of(raw: [i32; 6]) -> [f32; 6] {
    raw.map(|v| (v as f32 / FULL_SCALE).clamp(-1.0, 1.0))
}
