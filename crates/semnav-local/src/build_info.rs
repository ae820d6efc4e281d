//! What the embedded llama.cpp was compiled for: the CPU features its kernels use (AVX2, AVX-512, AMX,
//! ...), as llama.cpp reports them. llama.cpp is built for the building CPU (`.cargo/llama-host.cmake`),
//! so this says what a decision's speed rests on, and whether AMX is in (`GGML_SEMNAV_NO_AMX=1` at build
//! time leaves it out).

use std::ffi::CStr;
use std::sync::OnceLock;

/// The CPU backend's compiled-in features, in llama.cpp's order and spelling (`AVX2`, `AVX512`,
/// `AVX512_VNNI`, `AMX_INT8`, ...). Only features that are in are listed.
pub fn cpu_features() -> &'static [String] {
    static FEATURES: OnceLock<Vec<String>> = OnceLock::new();
    FEATURES.get_or_init(|| parse_cpu_features(&system_info()))
}

/// Whether the embedded llama.cpp uses AMX (its int8 tile kernels).
pub fn has_amx() -> bool {
    cpu_features().iter().any(|f| f.starts_with("AMX"))
}

/// llama.cpp's own report, `"CPU : SSE3 = 1 | AVX = 1 | ... | "`, one section per backend.
fn system_info() -> String {
    // The bindings (llama-cpp-2) do not wrap this call. It returns a pointer to a static string that
    // it rewrites on each call: called once (OnceLock above) and copied at once.
    #[allow(unsafe_code)]
    // SAFETY: `llama_print_system_info` takes no arguments and returns a pointer to a NUL-terminated
    // string owned by llama.cpp, valid until the next call; it is copied before this returns, and
    // `cpu_features` calls this at most once.
    let text = unsafe { CStr::from_ptr(llama_cpp_sys_2::llama_print_system_info()) };
    text.to_string_lossy().into_owned()
}

/// The names of the `CPU` section's features whose value is not `0`.
fn parse_cpu_features(info: &str) -> Vec<String> {
    // Sections follow one another as "NAME : A = 1 | B = 1 | NAME2 : ...": a section's name is the
    // text before " : ", and the features run until the next name.
    let mut features = Vec::new();
    let mut in_cpu = false;
    for item in info.split('|').map(str::trim).filter(|i| !i.is_empty()) {
        let item = match item.split_once(" : ") {
            Some((backend, first)) => {
                in_cpu = backend.trim() == "CPU";
                first.trim()
            }
            None => item,
        };
        if !in_cpu {
            continue;
        }
        if let Some((name, value)) = item.split_once(" = ") {
            if value.trim() != "0" {
                features.push(name.trim().to_string());
            }
        }
    }
    features
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cpu_section_is_read_and_other_backends_are_not() {
        let info = "CPU : SSE3 = 1 | AVX2 = 1 | AMX_INT8 = 1 | OPENMP = 0 | REPACK = 1 | \
                    BLAS : ACCELERATE = 1 | ";
        assert_eq!(parse_cpu_features(info), ["SSE3", "AVX2", "AMX_INT8", "REPACK"]);
        assert!(parse_cpu_features("Metal : EMBED_LIBRARY = 1 | ").is_empty());
        assert!(parse_cpu_features("").is_empty());
    }

    /// Whether cmake's `if()` takes `value` (a variable's text, or none) for true.
    fn cmake_true(value: Option<&str>) -> bool {
        let Some(v) = value.map(str::to_ascii_uppercase) else {
            return false;
        };
        let falsy = ["", "0", "OFF", "NO", "FALSE", "N", "IGNORE", "NOTFOUND"];
        !(falsy.contains(&v.as_str()) || v.ends_with("-NOTFOUND"))
    }

    /// llama.cpp is built for this CPU, so what it reports follows /proc/cpuinfo: AVX2 and AVX-512
    /// where the CPU has them, AMX where it has it unless the build left it out.
    #[test]
    #[cfg(all(target_os = "linux", target_arch = "x86_64"))]
    fn the_report_follows_the_cpu() {
        let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
        let Some(flags) = cpuinfo.lines().find(|l| l.starts_with("flags")) else {
            return;
        };
        let cpu_has = |flag: &str| flags.split_whitespace().any(|f| f == flag);
        let built = cpu_features();
        let built_has = |feature: &str| built.iter().any(|f| f == feature);
        assert_eq!(built_has("AVX2"), cpu_has("avx2"), "{built:?}");
        assert_eq!(built_has("AVX512"), cpu_has("avx512f"), "{built:?}");
        assert_eq!(
            has_amx(),
            cpu_has("amx_int8") && !cmake_true(option_env!("GGML_SEMNAV_NO_AMX")),
            "{built:?}"
        );
    }
}
