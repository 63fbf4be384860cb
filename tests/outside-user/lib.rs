//! The README's code blocks, compiled and run as the doctests of a crate outside the workspace.
#![doc = include_str!("../../README.md")]
