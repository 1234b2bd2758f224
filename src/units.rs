//! Unit aliases. Every public number in this crate is in SI units, and its
//! name or doc says which: metres, seconds, metres per second, radians.

/// Length in metres.
pub type Meter = f64;
/// Time in seconds.
pub type Second = f64;
/// Speed in metres per second.
pub type MeterPerSecond = f64;
/// Angle in radians.
pub type Radian = f64;
/// Curvature in 1/m.
pub type PerMeter = f64;
/// Mass in kilograms.
pub type Kilogram = f64;
/// Areal density in kg/m².
pub type KilogramPerSquareMeter = f64;
/// Force in newtons.
pub type Newton = f64;
/// Acceleration in m/s².
pub type MeterPerSecondSquared = f64;
