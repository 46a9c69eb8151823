// MAVLink codec: encoding a setpoint, parsing a PX4-like telemetry stream, garbage resync.
#include <benchmark/benchmark.h>

#include <vector>

#include "hardware/mavlink/frame.hpp"
#include "hardware/mavlink/messages.hpp"
#include "hardware/mavlink/parser.hpp"

namespace {

using namespace msh::mavlink;

void BM_EncodeSetpoint(benchmark::State& state) {
  SetPositionTargetLocalNed sp;
  sp.x = 10.0F, sp.y = -3.0F, sp.z = -10.0F, sp.yaw = 1.0F, sp.type_mask = 0x9F8;
  std::uint8_t seq = 0;
  for (auto _ : state) {
    EncodedFrame f = encode(sp, FrameHeader{seq++, 1, 191});
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_EncodeSetpoint);

std::vector<std::uint8_t> telemetry_stream(int n) {
  std::vector<std::uint8_t> s;
  for (int i = 0; i < n; ++i) {
    const auto seq = static_cast<std::uint8_t>(i);
    Odometry od;
    od.x = 1.0F * static_cast<float>(i), od.pose_covariance[0] = 0.1F, od.quality = 90;
    Attitude at;
    at.yaw = 0.5F;
    LocalPositionNed lp;
    lp.z = -10.0F;
    for (const EncodedFrame& f :
         {encode(od, FrameHeader{seq, 1, 1}), encode(at, FrameHeader{seq, 1, 1}),
          encode(lp, FrameHeader{seq, 1, 1})}) {
      s.insert(s.end(), f.view().begin(), f.view().end());
    }
  }
  return s;
}

void BM_ParseTelemetry(benchmark::State& state) {
  const std::vector<std::uint8_t> s = telemetry_stream(100);
  std::size_t frames = 0;
  for (auto _ : state) {
    Parser p;
    p.feed(s, [&](const Frame& f) { frames += f.wire_length; });
  }
  benchmark::DoNotOptimize(frames);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * s.size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 300));
}
BENCHMARK(BM_ParseTelemetry);

void BM_ParseGarbage(benchmark::State& state) {
  std::vector<std::uint8_t> s(64 * 1024);
  std::uint64_t x = 88172645463325252ULL;
  for (auto& b : s) {  // xorshift64: garbage with the occasional magic byte
    x ^= x << 13U, x ^= x >> 7U, x ^= x << 17U;
    b = static_cast<std::uint8_t>(x);
  }
  for (auto _ : state) {
    Parser p;
    p.feed(s, nullptr);
    benchmark::DoNotOptimize(p.stats().garbage_bytes);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * s.size()));
}
BENCHMARK(BM_ParseGarbage);

}  // namespace
