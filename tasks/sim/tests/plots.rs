//! Plots of worlds and episodes render (PNG and SVG) with the embedded font.

use sim::bench::command_pattern;
use sim::{RobotInterface, Sim, SimConfig, Trace, World};

#[test]
fn worlds_and_episodes_plot_to_png_and_svg() {
    let dir = std::env::temp_dir().join(format!("sim-plots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let world = World::builtin("t3").unwrap();
    let png = dir.join("t3.png");
    sim::plot::plot(&world, None, "world t3", &png).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    assert!(bytes.len() > 10_000);

    let mut sim = Sim::new(World::builtin("t2").unwrap(), SimConfig::with_seed(1)).unwrap();
    let mut trace = Trace::default();
    for k in 0..100 {
        sim.command(command_pattern(k));
        for _ in 0..2 {
            sim.step();
            trace.capture(&sim);
        }
    }
    assert_eq!(trace.robot.len(), 200);
    assert_eq!(trace.obstacles.len(), 4);
    let svg = dir.join("t2.svg");
    sim::plot::plot(sim.world(), Some(&trace), "episode t2", &svg).unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("<svg") && text.contains("room_nw") && text.contains("robot"));
    let bad = sim::plot::plot(&world, None, "x", &dir.join("t3.jpg")).unwrap_err();
    assert!(bad.to_string().contains(".png or .svg"));
    std::fs::remove_dir_all(&dir).unwrap();
}
