#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "scenarios/trial_record.hpp"

namespace msh::reports {
class CsvWriter;
}

namespace msh::montecarlo {

/// The column order of trials.csv (docs/campaign-outputs.md), given the campaign's disp.* names.
std::vector<std::string> trials_header(const std::vector<std::string>& dispersed_names);

/// Writes a campaign directory one finished trial at a time (docs/campaign-outputs.md).
///
/// Per trial, its series file is written atomically, then its rows are appended to
/// events.csv, transitions.csv and timing.csv, and last to trials.csv: a trial is finished
/// exactly when its trials.csv row is complete. Opening with resume=true keeps the finished
/// trials (cutting a torn row), drops other files' rows of unfinished trials, and reports which
/// indices are done, so an interrupted campaign (Ctrl-C or kill -9) continues without losing or
/// duplicating a trial.
class CampaignWriter {
 public:
  CampaignWriter(const std::filesystem::path& dir, const std::vector<std::string>& dispersed_names,
                 bool resume);
  CampaignWriter(const CampaignWriter&) = delete;
  CampaignWriter& operator=(const CampaignWriter&) = delete;
  CampaignWriter(CampaignWriter&&) = delete;
  CampaignWriter& operator=(CampaignWriter&&) = delete;
  ~CampaignWriter();

  /// Indices already finished (sorted), from trials.csv when resuming.
  [[nodiscard]] const std::vector<std::uint64_t>& done() const { return done_; }
  /// Appends one finished trial: write_series, then write_rows.
  void write(const scenarios::TrialRecord& record);
  /// Writes the trial's series file (series/INDEX.csv, atomically). Thread-safe: the campaign's
  /// workers call it, so the formatting is not left to the thread that appends the rows.
  void write_series(const scenarios::TrialRecord& record) const;
  /// Appends the trial's rows (events, transitions, timing, then the trials.csv row, the commit
  /// point). Its series file must be written already.
  void write_rows(const scenarios::TrialRecord& record);
  /// Flushes and closes all files.
  void close();

 private:
  std::filesystem::path dir_;
  std::vector<std::string> dispersed_names_;
  std::vector<std::uint64_t> done_;
  std::unique_ptr<reports::CsvWriter> trials_;
  std::unique_ptr<reports::CsvWriter> events_;
  std::unique_ptr<reports::CsvWriter> transitions_;
  std::unique_ptr<reports::CsvWriter> timing_;
};

/// Header of events.csv / transitions.csv / timing.csv / series files.
/// (reports/campaign_columns.hpp holds the lists.)
extern const std::vector<std::string>& kEventsHeader;
extern const std::vector<std::string>& kTransitionsHeader;
extern const std::vector<std::string>& kTimingHeader;
extern const std::vector<std::string>& kSeriesHeader;

/// Merges shard directories into `out`: rows of every file ordered by trial index, series files
/// copied. The result is byte-identical to one unsharded run. Throws on overlapping shards or
/// mismatching headers.
void merge_campaign_dirs(const std::vector<std::filesystem::path>& shards,
                         const std::filesystem::path& out);

}  // namespace msh::montecarlo
