//! What each lesson does beyond what the shared tests check for every lesson: one module per
//! lesson, named by its id.

mod assignment;
mod basis_3d;
mod conclusion;
mod converter;
mod cost;
mod errata;
mod euler_angles;
mod gimbal_lock;
mod quaternions;
mod rotating_vectors;
mod rotation_2d;
mod slerp;
mod usability;
