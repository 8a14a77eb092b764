//! Line and scatter charts with linear or log10 axes, several series and a legend.

use crate::output::{self, DrawResult};
use crate::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    Line,
    Points,
    LineAndPoints,
}

/// One named series of (x, y) points.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub mark: Mark,
}

impl Series {
    pub fn line(label: &str, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.to_string(),
            points,
            mark: Mark::Line,
        }
    }
    pub fn points(label: &str, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.to_string(),
            points,
            mark: Mark::Points,
        }
    }
}

/// A chart: title, axis labels (with units), log or linear axes and its series.
#[derive(Debug, Clone)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    pub series: Vec<Series>,
    pub size: (u32, u32),
}

impl Chart {
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Chart {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            x_log: false,
            y_log: false,
            series: Vec::new(),
            size: (900, 600),
        }
    }

    pub fn log_x(mut self) -> Self {
        self.x_log = true;
        self
    }

    pub fn log_y(mut self) -> Self {
        self.y_log = true;
        self
    }

    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Write the chart as PNG and SVG: `stem` gets the extensions `.png` and `.svg` (drawn
    /// at once on two threads: the PNG's rasterisation is most of a chart's time).
    pub fn write(&self, stem: &Path) -> Result<(), PlotError> {
        let (png, svg) = std::thread::scope(|scope| {
            let png = scope.spawn(|| {
                output::png(&stem.with_extension("png"), self.size, |root| {
                    self.draw(root)
                })
            });
            let svg = output::svg(&stem.with_extension("svg"), self.size, |root| {
                self.draw(root)
            });
            let png = png.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
            (png, svg)
        });
        png.and(svg)
    }

    /// The data range on each axis (positive values only on a log axis), padded a little.
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let pick = |log: bool, f: &dyn Fn(&(f64, f64)) -> f64| {
            let vals = self
                .series
                .iter()
                .flat_map(|s| s.points.iter())
                .map(f)
                .filter(|v| v.is_finite() && (!log || *v > 0.0));
            let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            if !lo.is_finite() {
                return if log { (1.0, 10.0) } else { (0.0, 1.0) };
            }
            if log {
                let (l, h) = (lo.log10(), hi.log10());
                let pad = ((h - l) * 0.04).max(0.05);
                (10f64.powf(l - pad), 10f64.powf(h + pad))
            } else {
                let pad = ((hi - lo) * 0.04)
                    .max(hi.abs().max(lo.abs()) * 1e-3)
                    .max(1e-12);
                (lo - pad, hi + pad)
            }
        };
        (pick(self.x_log, &|p| p.0), pick(self.y_log, &|p| p.1))
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DrawResult {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(e)?;
        let ((x0, x1), (y0, y1)) = self.ranges();
        let mut builder = ChartBuilder::on(&root);
        builder
            .caption(&self.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(80);
        // One code path per axis kind; plotters types differ for linear and log coordinates.
        macro_rules! body {
            ($chart:expr) => {{
                let mut chart = $chart;
                chart
                    .configure_mesh()
                    .x_desc(self.x_label.as_str())
                    .y_desc(self.y_label.as_str())
                    .label_style(("sans-serif", 14))
                    .axis_desc_style(("sans-serif", 16))
                    .x_label_formatter(&|v| tick_label(*v, self.x_log))
                    .y_label_formatter(&|v| tick_label(*v, self.y_log))
                    .draw()
                    .map_err(e)?;
                for (i, s) in self.series.iter().enumerate() {
                    let color = Palette99::pick(i).to_rgba();
                    let pts: Vec<(f64, f64)> = s
                        .points
                        .iter()
                        .copied()
                        .filter(|p| {
                            p.0.is_finite()
                                && p.1.is_finite()
                                && (!self.x_log || p.0 > 0.0)
                                && (!self.y_log || p.1 > 0.0)
                        })
                        .collect();
                    let style = ShapeStyle::from(color).stroke_width(2);
                    if s.mark != Mark::Points {
                        chart
                            .draw_series(LineSeries::new(pts.clone(), style))
                            .map_err(e)?
                            .label(s.label.as_str())
                            .legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 18, y)], style)
                            });
                    }
                    if s.mark != Mark::Line {
                        let ann = chart
                            .draw_series(
                                pts.iter()
                                    .map(|&p| Circle::new(p, 3, ShapeStyle::from(color).filled())),
                            )
                            .map_err(e)?;
                        if s.mark == Mark::Points {
                            ann.label(s.label.as_str()).legend(move |(x, y)| {
                                Circle::new((x + 9, y), 3, ShapeStyle::from(color).filled())
                            });
                        }
                    }
                }
                if self.series.iter().any(|s| !s.label.is_empty()) {
                    chart
                        .configure_series_labels()
                        .background_style(WHITE.mix(0.85))
                        .border_style(BLACK)
                        .label_font(("sans-serif", 14))
                        .position(SeriesLabelPosition::UpperLeft)
                        .draw()
                        .map_err(e)?;
                }
            }};
        }
        match (self.x_log, self.y_log) {
            (false, false) => body!(builder.build_cartesian_2d(x0..x1, y0..y1).map_err(e)?),
            (true, false) => body!(builder
                .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
                .map_err(e)?),
            (false, true) => body!(builder
                .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                .map_err(e)?),
            (true, true) => body!(builder
                .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                .map_err(e)?),
        }
        root.present().map_err(e)
    }
}

/// A tick label: `1e-8` style on a log axis, a short decimal on a linear one.
fn tick_label(v: f64, log: bool) -> String {
    let a = v.abs();
    if log || (a != 0.0 && !(1e-3..1e5).contains(&a)) {
        let s = format!("{v:.1e}");
        s.replace(".0e", "e")
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s.is_empty() || s == "-" {
            "0".into()
        } else {
            s.to_string()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_png_and_svg_with_log_axes() {
        let dir = std::env::temp_dir().join(format!("roadgrip-chart-{}", std::process::id()));
        let pts: Vec<(f64, f64)> = (0..50)
            .map(|i| (10f64.powf(i as f64 / 10.0), 1.0 + i as f64))
            .collect();
        Chart::new("test", "frequency (Hz)", "modulus (Pa)")
            .log_x()
            .log_y()
            .with(Series::line("model", pts.clone()))
            .with(Series::points("data", pts))
            .write(&dir.join("c"))
            .unwrap();
        let png = std::fs::read(dir.join("c.png")).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = std::fs::read_to_string(dir.join("c.svg")).unwrap();
        assert!(svg.contains("<svg") && svg.contains("modulus (Pa)"));
        std::fs::remove_dir_all(dir).unwrap();
    }
}
