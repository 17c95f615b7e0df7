//! Figures 2 and 3: the arena to scale with each policy's first evaluation run (the robot's
//! body and sensors drawn where the simulator puts them, [`entrobot_sim::Body`]), and the 16
//! sensor states.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::chart::{BORDER, INK, PlotResult, hex};
use crate::data::{Move, Results};
use crate::figures::{Figure, SeriesInfo, SeriesKind};
use entrobot_sim::{Body, Pose, SensorState};

/// The outline of the robot body (closed), its sensors FL, FR, RL, RR and a line from its
/// centre to its front, in world coordinates (cm), for the pose of move `m`.
struct RobotShape {
    body: Vec<(f64, f64)>,
    sensors: [(f64, f64); 4],
    nose: [(f64, f64); 2],
}

fn robot_shape(m: &Move, body: &Body) -> RobotShape {
    let pose = Pose {
        x: m.x,
        y: m.y,
        heading: m.heading,
    };
    let mut outline = body.corners_at(pose).to_vec();
    outline.push(outline[0]);
    RobotShape {
        body: outline,
        sensors: body.sensors_at(pose),
        nose: [(m.x, m.y), Body::to_world(pose, body.front())],
    }
}

pub(crate) fn arena_figure(r: &Results) -> PlotResult<Figure> {
    let w = &r.manifest.world;
    let (aw, ah) = (w.arena_width, w.arena_height);
    let robot = Body::of(w);
    let pad = 8.0f64; // cm of dark border drawn around the white area
    let scale = 230.0 / (aw + 2.0 * pad); // pixels per cm
    let plot_w = ((aw + 2.0 * pad) * scale).round() as u32;
    let plot_h = ((ah + 2.0 * pad) * scale).round() as u32;
    let (margin, xl, yl, title_h) = (6u32, 30u32, 38u32, 22u32);
    let panel_w = plot_w + yl + 2 * margin;
    let panel_h = plot_h + xl + 2 * margin + title_h;
    let n = r.trajectories.len().max(1);
    let cols = n.min(3);
    let rows = n.div_ceil(cols);
    let legend_h = 34u32;
    let width = panel_w * cols as u32;
    let height = panel_h * rows as u32 + legend_h;
    let start_c = RGBColor(0x1e, 0x7a, 0x3a);
    let end_c = RGBColor(0xb0, 0x24, 0x24);
    let path_c = RGBColor(0x2b, 0x5c, 0xb8);

    let mut svg = String::new();
    let mut series = Vec::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let (grid, legend) = root.split_vertically(panel_h * rows as u32);
        let panels = grid.split_evenly((rows, cols));
        for ((policy, moves), panel) in r.trajectories.iter().zip(panels) {
            let (title, body) = panel.split_vertically(title_h);
            title.draw(&Text::new(
                format!("policy {policy}: first run, {} moves", moves.len()),
                (yl as i32 + margin as i32, 5),
                ("sans-serif", 13).into_font().color(&INK),
            ))?;
            let x_range = -pad..(-pad + plot_w as f64 / scale);
            let y_range = -pad..(-pad + plot_h as f64 / scale);
            let mut chart = ChartBuilder::on(&body)
                .margin(margin)
                .x_label_area_size(xl)
                .y_label_area_size(yl)
                .build_cartesian_2d(x_range.clone(), y_range.clone())?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(3)
                .y_labels(4)
                .x_desc("x (cm)")
                .y_desc("y (cm)")
                .axis_desc_style(("sans-serif", 11))
                .label_style(("sans-serif", 10))
                .draw()?;
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x_range.start, y_range.start), (x_range.end, y_range.end)],
                BORDER.filled(),
            )))?;
            chart.draw_series(std::iter::once(Rectangle::new(
                [(0.0, 0.0), (aw, ah)],
                WHITE.filled(),
            )))?;
            chart.draw_series(LineSeries::new(
                moves.iter().map(|m| (m.x, m.y)),
                path_c.stroke_width(1),
            ))?;
            series.push(SeriesInfo {
                name: format!("policy {policy} path"),
                kind: SeriesKind::Path,
                color: hex(path_c),
                points: moves.len(),
            });
            for (m, color, width) in [(moves.first(), start_c, 2u32), (moves.last(), end_c, 2u32)] {
                let Some(m) = m else { continue };
                let shape = robot_shape(m, &robot);
                chart.draw_series(std::iter::once(PathElement::new(
                    shape.body,
                    color.stroke_width(width),
                )))?;
                chart.draw_series(std::iter::once(PathElement::new(
                    shape.nose.to_vec(),
                    color.stroke_width(2),
                )))?;
                for (i, p) in shape.sensors.iter().enumerate() {
                    let dark = m.state & (1 << i) != 0;
                    let fill = if dark { BLACK.filled() } else { WHITE.filled() };
                    chart.draw_series(std::iter::once(Circle::new(*p, 3, fill)))?;
                    chart.draw_series(std::iter::once(Circle::new(
                        *p,
                        3,
                        BLACK.stroke_width(1),
                    )))?;
                }
            }
        }
        // The legend strip.
        let font = ("sans-serif", 13).into_font().color(&INK);
        let y = 16;
        legend.draw(&PathElement::new(
            vec![(12, y), (40, y)],
            path_c.stroke_width(2),
        ))?;
        legend.draw(&Text::new(
            "path of the robot's centre",
            (46, y - 7),
            font.clone(),
        ))?;
        let mut x = 250;
        for (c, label) in [(start_c, "start pose"), (end_c, "last recorded pose")] {
            legend.draw(&Rectangle::new(
                [(x, y - 7), (x + 14, y + 7)],
                c.stroke_width(2),
            ))?;
            legend.draw(&Text::new(label, (x + 20, y - 7), font.clone()))?;
            x += 170;
        }
        legend.draw(&Circle::new((x, y), 4, BLACK.filled()))?;
        legend.draw(&Text::new("dark sensor", (x + 8, y - 7), font.clone()))?;
        x += 100;
        legend.draw(&Circle::new((x, y), 4, BLACK.stroke_width(1)))?;
        legend.draw(&Text::new("light sensor", (x + 8, y - 7), font))?;
        root.present()?;
    }
    Ok(Figure {
        file: "arena.svg",
        title: "Figure 2: the arena and the robot's paths".into(),
        caption: format!(
            "The arena to scale: the white area is {aw} × {ah} cm, surrounded by the dark border. \
             Each panel is the first frozen evaluation run of one policy ({} moves from the \
             start pose): the path of the robot's centre, the start pose and the pose before the \
             last move drawn as the {} cm square body with a line towards its front and its four \
             corner sensors, filled where the sensor reads dark.",
            r.manifest.evaluation_moves, w.robot_width
        ),
        svg,
        series,
    })
}

pub(crate) fn states_figure(r: &Results) -> PlotResult<Figure> {
    let counts = r.learning_state_counts();
    let total: u64 = counts.iter().sum();
    let (cell_w, cell_h, cols) = (190i32, 150i32, 4i32);
    let title_h = 40;
    let width = (cell_w * cols) as u32;
    let height = (title_h + cell_h * 4 + 10) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        root.draw(&Text::new(
            format!(
                "The 16 sensor states (front up) and how often each was met in the learning \
                 trial ({total} moves)"
            ),
            (12, 12),
            ("sans-serif", 15).into_font().color(&INK),
        ))?;
        for s in SensorState::all() {
            let i = s.index() as i32;
            let (cx, cy) = (
                (i % cols) * cell_w + cell_w / 2,
                title_h + (i / cols) * cell_h + 48,
            );
            let seen = counts[s.index()] > 0;
            let body_c = if seen {
                INK
            } else {
                RGBColor(0xb0, 0xb0, 0xb0)
            };
            let h = 30;
            root.draw(&Rectangle::new(
                [(cx - h, cy - h), (cx + h, cy + h)],
                body_c.stroke_width(2),
            ))?;
            // The front: a small arrow on the top edge.
            root.draw(&Polygon::new(
                vec![
                    (cx - 7, cy - h + 12),
                    (cx + 7, cy - h + 12),
                    (cx, cy - h + 2),
                ],
                body_c.filled(),
            ))?;
            // FL top-left, FR top-right, RL bottom-left, RR bottom-right.
            let corners = [
                (cx - h, cy - h),
                (cx + h, cy - h),
                (cx - h, cy + h),
                (cx + h, cy + h),
            ];
            for (b, p) in corners.iter().enumerate() {
                let dark = s.bits() & (1 << b) != 0;
                let fill = if dark { BLACK.filled() } else { WHITE.filled() };
                root.draw(&Circle::new(*p, 8, fill))?;
                root.draw(&Circle::new(*p, 8, body_c.stroke_width(2)))?;
            }
            let font = ("sans-serif", 13)
                .into_font()
                .color(&body_c)
                .pos(Pos::new(HPos::Center, VPos::Top));
            let text = format!("{} = {}", s.bits(), s.name());
            root.draw(&Text::new(text.clone(), (cx, cy + h + 14), font.clone()))?;
            let c = counts[s.index()];
            let freq = if total > 0 {
                format!("{c} ({:.1}%)", 100.0 * c as f64 / total as f64)
            } else {
                "0".into()
            };
            let text = if seen { freq } else { "never met".into() };
            root.draw(&Text::new(text.clone(), (cx, cy + h + 32), font))?;
        }
        root.present()?;
    }
    let series = SensorState::all()
        .map(|s| SeriesInfo {
            name: s.name(),
            kind: SeriesKind::Markers,
            color: hex(INK),
            points: counts[s.index()] as usize,
        })
        .collect();
    Ok(Figure {
        file: "states.svg",
        title: "Figure 3: the robot's sensor states".into(),
        caption: format!(
            "The 16 sensor states, numbered by the bitmask FL = 1, FR = 2, RL = 4, RR = 8, each \
             drawn as the robot seen from above with its front up and its dark sensors filled, \
             with how many of the {total} decision points of the learning trial met it (grey: \
             never met)."
        ),
        svg,
        series,
    })
}
