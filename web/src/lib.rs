//! The browser dashboard.
