#include "rfem/studies/sweep_store.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rfem/studies/atomic_file.hpp"

namespace rfem::studies {
namespace {

std::string pointKey(const std::vector<std::string>& values) {
    std::string key;
    for (const std::string& v : values) key += v + '\x1f';
    return key;
}

}  // namespace

SweepStore::SweepStore(const SweepStudy& study, std::string path, double flushSeconds)
    : study_(study), path_(std::move(path)), flushSeconds_(flushSeconds), lines_(study.size()),
      done_(study.size(), false), lastFlush_(std::chrono::steady_clock::now()) {}

size_t SweepStore::resume(std::string& note) {
    note.clear();
    std::ifstream in(path_, std::ios::binary);
    if (!in) return 0;
    std::ostringstream s;
    s << in.rdbuf();
    const CsvTable table = parseCsvTable(s.str());
    const std::string digestLine = "# rfem sweep: scene digest " + study_.digest();
    bool sameScene = false;
    for (const std::string& c : table.comments) sameScene |= c.rfind(digestLine, 0) == 0;
    if (!sameScene) {
        note = path_ + " is of another scene (or not a sweep's): it is replaced, no rows taken from it";
        return 0;
    }
    if (table.header != csvFields(study_.header())) {
        note = path_ + " has other columns (other --vary keys or --metrics): it is replaced, no rows taken from it";
        return 0;
    }
    std::unordered_map<std::string, size_t> pointOf;
    for (size_t p = 0; p < study_.size(); ++p) pointOf.emplace(pointKey(study_.plan().values(p)), p);
    const size_t keys = study_.plan().axes.size();
    const int status = table.column("status");
    std::lock_guard<std::mutex> lock(mutex_);
    size_t taken = 0;
    for (const std::vector<std::string>& row : table.rows) {
        if (row.size() != table.header.size()) continue;  // not a whole row
        if (row[static_cast<size_t>(status)] == "cancelled") continue;  // run it again
        const auto it = pointOf.find(pointKey(std::vector<std::string>(row.begin(), row.begin() + static_cast<long>(keys))));
        if (it == pointOf.end() || done_[it->second]) continue;  // not a point of this study
        std::string line;
        for (size_t k = 0; k < row.size(); ++k) line += (k ? "," : "") + csvField(row[k]);
        lines_[it->second] = line;
        done_[it->second] = true;
        ++doneCount_, ++taken;
    }
    return taken;
}

bool SweepStore::done(size_t point) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_[point];
}

size_t SweepStore::doneCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return doneCount_;
}

std::vector<size_t> SweepStore::pending() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<size_t> p;
    for (size_t k = 0; k < done_.size(); ++k)
        if (!done_[k]) p.push_back(k);
    return p;
}

void SweepStore::record(size_t point, std::string line) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (point >= lines_.size()) throw std::out_of_range("sweep point " + std::to_string(point) + " out of range");
    if (!done_[point]) ++doneCount_;
    done_[point] = true;
    lines_[point] = std::move(line);
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - lastFlush_).count();
    if (since >= flushSeconds_) flushLocked();
}

void SweepStore::flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    flushLocked();
}

std::string SweepStore::text() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return textLocked();
}

std::string SweepStore::textLocked() const {
    std::string text = study_.preamble() + "\n" + study_.provenanceComments() + study_.header() + "\n";
    for (size_t k = 0; k < lines_.size(); ++k)
        if (done_[k]) text += lines_[k] + "\n";
    return text;
}

void SweepStore::flushLocked() {
    const auto start = std::chrono::steady_clock::now();
    writeFileAtomically(path_, textLocked());
    lastFlush_ = std::chrono::steady_clock::now();
    const double took = std::chrono::duration<double>(lastFlush_ - start).count();
    if (10.0 * took > flushSeconds_) flushSeconds_ = 10.0 * took;
}

}  // namespace rfem::studies
