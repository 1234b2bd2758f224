//! The engine model: every board a rapier2d rigid body (filled in by the
//! engine work; see issue 4).
