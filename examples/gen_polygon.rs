//! Write a generated simple polygon as AGPLIB `.pol` text (integer coordinates).
//!   cargo run --release --example gen_polygon -- star 100000 [seed] > star.pol
//! Families: star, skyline, comb, space-partition.

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let family = args.get(1).map(String::as_str).unwrap_or("star");
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let mut rng = vigil::testing::gen::Rng(seed);
    let v = match family {
        "star" => vigil::testing::gen::star(n, 1 << 30, &mut rng),
        "skyline" => vigil::testing::gen::skyline(n / 2, 1000, &mut rng),
        "comb" => vigil::testing::gen::comb(n / 4),
        "space-partition" => vigil::testing::gen::space_partition(n, 1 << 30, &mut rng),
        other => {
            eprintln!("unknown family {other} (star, skyline, comb, space-partition)");
            std::process::exit(2);
        }
    };
    let mut s = String::with_capacity(v.len() * 24);
    s += &v.len().to_string();
    for p in &v {
        s += &format!(" {} {}", p[0], p[1]);
    }
    println!("{s}");
}
