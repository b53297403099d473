//! Renders figures to PNG for looking at them: every `.svg` (through resvg, with the system's
//! fonts) and the first, middle and last frames of every `.gif` found in the directories given.
//!
//! `cargo run -p shepherd-experiments --example figure_png -- OUT_DIR PREFIX DIR...`
//! writes `OUT_DIR/PREFIX-<name>.png` (and `PREFIX-<name>-frame<k>.png` for a GIF).

use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [out, prefix, dirs @ ..] = args.as_slice() else {
        eprintln!("usage: figure_png OUT_DIR PREFIX DIR...");
        std::process::exit(2);
    };
    std::fs::create_dir_all(out).expect("create OUT_DIR");
    let mut fonts = resvg::usvg::fontdb::Database::new();
    fonts.load_system_fonts();
    // fontdb's "sans-serif" is Arial, which a Linux machine seldom has.
    fonts.set_sans_serif_family("DejaVu Sans");
    let options = resvg::usvg::Options {
        fontdb: std::sync::Arc::new(fonts),
        ..resvg::usvg::Options::default()
    };
    for dir in dirs {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .expect("read DIR")
            .filter_map(Result::ok)
            .map(|e| e.path())
            .collect();
        entries.sort();
        for path in entries {
            let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
            match path.extension().and_then(|e| e.to_str()) {
                Some("svg") => {
                    let data = std::fs::read(&path).unwrap();
                    let tree = resvg::usvg::Tree::from_data(&data, &options).unwrap();
                    let size = tree.size().to_int_size();
                    let mut pixmap =
                        resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
                    pixmap.fill(resvg::tiny_skia::Color::WHITE);
                    resvg::render(&tree, Default::default(), &mut pixmap.as_mut());
                    save(
                        &pixmap,
                        &Path::new(out).join(format!("{prefix}-{stem}.png")),
                    );
                }
                Some("gif") => {
                    let mut opts = gif::DecodeOptions::new();
                    opts.set_color_output(gif::ColorOutput::RGBA);
                    let mut d = opts.read_info(std::fs::File::open(&path).unwrap()).unwrap();
                    let (w, h) = (u32::from(d.width()), u32::from(d.height()));
                    let mut frames = Vec::new();
                    while let Some(f) = d.read_next_frame().unwrap() {
                        frames.push(f.buffer.to_vec());
                    }
                    let picks = [0, frames.len() / 2, frames.len().saturating_sub(1)];
                    for (k, &i) in picks.iter().enumerate() {
                        let mut pixmap = resvg::tiny_skia::Pixmap::new(w, h).unwrap();
                        pixmap.data_mut().copy_from_slice(&frames[i]);
                        save(
                            &pixmap,
                            &Path::new(out).join(format!("{prefix}-{stem}-frame{k}.png")),
                        );
                    }
                }
                _ => {}
            }
        }
    }
}

fn save(pixmap: &resvg::tiny_skia::Pixmap, path: &Path) {
    pixmap.save_png(path).unwrap();
    println!("{}", path.display());
}
