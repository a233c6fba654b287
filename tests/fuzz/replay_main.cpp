// Runs the fuzz target once on each file or directory of files given, for builds without
// libFuzzer (g++, the ASan suite): the seed corpus and every input that once found a bug are
// replayed by ctest. Fails if the target aborts (the process dies), a path cannot be read or
// there is no input at all.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// Returns the number of inputs run (1), or 0 if the file cannot be read.
int replay(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
        return 0;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
    std::fflush(stdout);  // the name is printed before a crash in the target
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    int count = 0;
    bool unreadable = false;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path arg(argv[i]);
        if (std::filesystem::is_directory(arg)) {
            for (const auto& entry : std::filesystem::directory_iterator(arg))
                if (entry.is_regular_file() && entry.path().filename().string().front() != '.') {
                    const int ran = replay(entry.path());
                    count += ran;
                    unreadable |= ran == 0;
                }
        } else {
            const int ran = replay(arg);
            count += ran;
            unreadable |= ran == 0;
        }
    }
    std::printf("replay: %d inputs\n", count);
    return count > 0 && !unreadable ? 0 : 1;
}
