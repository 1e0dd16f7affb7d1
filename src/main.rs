#![forbid(unsafe_code)]

// mimalloc: the exact kernels allocate and free millions of small big integers (a tenth of a
// large verdict's time went to glibc's malloc and free); a faster allocator changes no result.
#[cfg(feature = "mimalloc")]
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    std::process::exit(vigil::cli::run());
}
