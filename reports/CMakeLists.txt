find_package(nlohmann_json REQUIRED)
# Campaign outputs: CSV writer/reader and the self-contained HTML report. std + nlohmann-json
# only: the report is regenerated from the campaign directory's files alone.
msh_library(msh_reports reports
  SOURCES csv.cpp base64.cpp html.cpp svg_chart.cpp campaign_data.cpp report.cpp report_assets.cpp
  DEPS msh_config nlohmann_json::nlohmann_json)
