//! Tools on the tire's 2D cross-section meshes: searching a section by place ([`locate`]) and
//! carrying per-cell quantities between two meshes of one section without loss ([`transfer`]):
//! powers (extensive, kept in total) from the rolling mesh's section to the thermal mesh's, and
//! temperatures (intensive, averaged over the overlaps) back.

pub mod locate;
pub mod transfer;

pub use transfer::SectionMap;
