//! roadgrip-structure: stage 3a, the tire's inflation and static footprint (thesis chapter
//! 3.3, 4.2.1), on the mechanics core [`roadgrip_mechanics`]: mount, inflate, load on the
//! plane road, measure the print; the calibration of the preset; the CalculiX cross-check
//! tools.

pub mod ccx_deck;
pub mod ccx_footprint;
pub mod ccx_results;
pub mod cli;
pub mod footprint;
pub mod output;
pub mod stage;
