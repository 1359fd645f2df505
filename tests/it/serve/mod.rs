//! The lab server (`gimbal serve`) over real SSH. Its panic test runs in a binary of its
//! own (`tests/serve_panic.rs`): that server takes the process's panic hook.

mod lab;
