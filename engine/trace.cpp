#include "engine/trace.hpp"

#include <cstdio>
#include <ostream>

namespace msh::engine {
namespace {
void csv_field(std::ostream& out, std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) {
    out << s;
    return;
  }
  out << '"';
  for (char c : s) {
    if (c == '"') out << '"';
    out << c;
  }
  out << '"';
}
}  // namespace

std::string digest_hex(std::uint64_t digest) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(digest));
  return buf;
}

void Trace::event(SimTime t, std::string_view source, std::string_view name,
                  std::string_view detail) {
  hash_.u64(static_cast<std::uint64_t>(Kind::kEvent));
  hash_.i64(t.ns());
  hash_.str(source);
  hash_.str(name);
  hash_.str(detail);
  ++count_;
  if (keep_records_) {
    records_.push_back(
        Record{t, Kind::kEvent, std::string(source), std::string(name), std::string(detail), 0.0});
  }
}

void Trace::sample(SimTime t, std::string_view source, std::string_view channel, double value) {
  hash_.u64(static_cast<std::uint64_t>(Kind::kSample));
  hash_.i64(t.ns());
  hash_.str(source);
  hash_.str(channel);
  hash_.f64(value);
  ++count_;
  if (keep_records_) {
    records_.push_back(
        Record{t, Kind::kSample, std::string(source), std::string(channel), std::string(), value});
  }
}

void Trace::write_csv(std::ostream& out) const {
  out << "time_s,kind,source,name,value,detail\n";
  char num[64];
  for (const Record& r : records_) {
    std::snprintf(num, sizeof num, "%.9f", r.t.seconds());
    out << num << ',' << (r.kind == Kind::kEvent ? "event" : "sample") << ',';
    csv_field(out, r.source);
    out << ',';
    csv_field(out, r.name);
    out << ',';
    if (r.kind == Kind::kSample) {
      std::snprintf(num, sizeof num, "%.17g", r.value);
      out << num;
    }
    out << ',';
    csv_field(out, r.detail);
    out << '\n';
  }
}

}  // namespace msh::engine
