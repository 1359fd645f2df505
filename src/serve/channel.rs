//! What passes between an SSH connection's handler (on the async threads) and the session
//! thread it started: the messages the connection sends its session ([`Msg`]), the
//! channel's sending side the session writes to ([`Out`]), and what a session needs to
//! start ([`Start`]).

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use russh::ChannelId;
use russh::server::Handle;

use super::roster::Student;
use super::terminal::Terminal;
use super::window::Window;
use crate::session::caps::Caps;

/// What the connection tells its session.
#[derive(Debug)]
pub enum Msg {
    /// Bytes the client typed (within the input rate).
    Bytes(Vec<u8>),
    /// The client's window changed (the size is in the session's [`Window`]).
    Resize,
    /// The channel or the connection is gone.
    Gone,
    /// The server is stopping.
    Stop,
    /// The lab changed (for a dashboard; see `hub`).
    Board,
    /// The client typed faster than the input rate, and some of it was dropped.
    Dropped,
}

/// How long one piece of output may wait for the client to take it; a client that
/// takes nothing for this long is gone.
const SEND_WAIT: Duration = Duration::from_secs(20);

/// The channel's sending side, used from the session's thread.
pub struct Out {
    pub handle: Handle,
    pub channel: ChannelId,
    pub runtime: tokio::runtime::Handle,
}

impl Out {
    /// Sends `bytes`; false when the client is gone (or took nothing for `SEND_WAIT`).
    pub fn send(&self, bytes: Vec<u8>) -> bool {
        if bytes.is_empty() {
            return true;
        }
        let (handle, channel) = (&self.handle, self.channel);
        // The timer is made inside the runtime's context (in the block), not before it.
        let sent = self.runtime.block_on(async move {
            tokio::time::timeout(SEND_WAIT, handle.data(channel, bytes)).await
        });
        matches!(sent, Ok(Ok(())))
    }

    /// Sends a line of text (its line breaks as a terminal in raw mode needs them).
    pub fn say(&self, text: &str) -> bool {
        self.send(format!("{}\r\n", text.replace('\n', "\r\n")).into_bytes())
    }

    /// Ends the channel with the exit status `status`.
    pub fn close(&self, status: u32) {
        let (handle, channel) = (&self.handle, self.channel);
        self.runtime.block_on(async {
            let _ = tokio::time::timeout(SEND_WAIT, async {
                let _ = handle.exit_status_request(channel, status).await;
                let _ = handle.eof(channel).await;
                let _ = handle.close(channel).await;
            })
            .await;
        });
    }
}

/// What a session needs to start.
pub struct Start {
    /// The connection's number (the seat's, in `Shared`).
    pub number: u64,
    /// Who signed in.
    pub who: Student,
    /// The client's window size, as it changes.
    pub window: Arc<Window>,
    /// Whether the student enrolled on this connection (the tutor says so).
    pub enrolled: bool,
    /// The client's terminal.
    pub terminal: Terminal,
    /// The drawing rules for it.
    pub caps: Caps,
    /// The client's address.
    pub peer: SocketAddr,
}
