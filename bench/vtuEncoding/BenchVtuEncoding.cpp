// bench_vtuEncoding FILE.vtu...: the cost of each binary .vtu encoding on real outputs.
// Every file is read once (readVtu), then written `repeats` times in each encoding
// (appended raw, appended base64, inline base64) in turn, so all encodings see the same
// tables in one run. Prints per file and in total: bytes, and the process CPU time of one
// write (clock(): the write is single-threaded), relative to appended raw.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "io/VtkIO.hpp"

namespace fs = std::filesystem;
using spherule::VtuEncoding;

namespace {

struct Encoding {
    VtuEncoding encoding;
    const char* name;
};
constexpr std::array<Encoding, 3> encodings = {{{VtuEncoding::appendedRaw, "appended raw"},
                                                 {VtuEncoding::appendedBase64, "appended base64"},
                                                 {VtuEncoding::inlineBase64, "inline base64"}}};

struct Cost {
    double bytes = 0;
    double seconds = 0;  // CPU seconds of one write
};

}  // namespace

int main(int argc, char** argv)
{
    int repeats = 5;
    std::vector<fs::path> files;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "-repeats" && a + 1 < argc)
            repeats = std::max(1, std::stoi(argv[++a]));
        else
            files.emplace_back(arg);
    }
    if (files.empty()) {
        std::fprintf(stderr, "usage: bench_vtuEncoding [-repeats N] FILE.vtu...\n");
        return 1;
    }
    const fs::path scratch = fs::temp_directory_path() / ("bench_vtuEncoding." + std::to_string(::getpid()));
    fs::create_directories(scratch);
    std::array<Cost, encodings.size()> total{};
    std::printf("%-40s %8s", "file", "points");
    for (const auto& e : encodings) std::printf(" | %15s bytes  CPU ms", e.name);
    std::printf("\n");
    try {
        for (const fs::path& file : files) {
            const spherule::PointTable table = spherule::readVtu(file);
            std::array<Cost, encodings.size()> cost{};
            for (int r = 0; r < repeats; ++r)
                for (std::size_t e = 0; e < encodings.size(); ++e) {  // interleaved: drifts hit all alike
                    const fs::path out = scratch / "particles.vtu";
                    const std::clock_t start = std::clock();
                    spherule::writeVtu(table, out, encodings[e].encoding);
                    cost[e].seconds += double(std::clock() - start) / CLOCKS_PER_SEC / repeats;
                    cost[e].bytes = static_cast<double>(fs::file_size(out));
                }
            std::printf("%-40s %8zu", file.string().substr(std::max<std::ptrdiff_t>(0, std::ptrdiff_t(file.string().size()) - 40)).c_str(),
                        table.size());
            for (std::size_t e = 0; e < encodings.size(); ++e) {
                std::printf(" | %21.0f %7.2f", cost[e].bytes, 1e3 * cost[e].seconds);
                total[e].bytes += cost[e].bytes;
                total[e].seconds += cost[e].seconds;
            }
            std::printf("\n");
        }
    } catch (const spherule::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        fs::remove_all(scratch);
        return 1;
    }
    fs::remove_all(scratch);
    std::printf("\ntotal over %zu files, %d writes each:\n", files.size(), repeats);
    for (std::size_t e = 0; e < encodings.size(); ++e)
        std::printf("  %-16s %12.0f bytes (%.3f x raw)  %9.2f ms CPU per file set (%.3f x raw)\n", encodings[e].name,
                    total[e].bytes, total[e].bytes / total[0].bytes, 1e3 * total[e].seconds,
                    total[e].seconds / total[0].seconds);
    return 0;
}
