// core's step recorders: the tactile cloud and the time series with its
// summary statistics (mean ± std over the steps in contact), and the time
// series read back.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/tactile_cloud_recorder.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::core {
namespace {

namespace fs = std::filesystem;

Contact contact(int link, double force_N) {
  Contact c;
  c.position = Eigen::Vector3d(0.1 * link, 0.2, 0.3);
  c.normal = Eigen::Vector3d(0, 1, 0);
  c.force_N = force_N;
  c.link = link;
  return c;
}

TEST(TimeSeriesRecorder, RowsAndStatisticsOverTheStepsInContact) {
  TimeSeriesRecorder series;
  const std::vector<Contact> two = {contact(1, 0.2), contact(4, 0.6)};
  const std::vector<Contact> one = {contact(2, 0.5)};
  series.record(StepRecord{0.000, {}, {}, 0});
  series.record(StepRecord{0.001, two, {}, 0});
  series.record(StepRecord{0.002, one, {}, 1});
  ASSERT_EQ(series.rows().size(), 3u);
  EXPECT_EQ(series.rows()[1].n_contacts, 2);
  EXPECT_DOUBLE_EQ(series.rows()[1].max_force_N, 0.6);
  EXPECT_DOUBLE_EQ(series.rows()[1].mean_force_N, 0.4);
  EXPECT_EQ(series.rows()[2].reference_index, 1);
  EXPECT_EQ(series.rows()[0].max_force_N, 0.0);

  // The step without contacts does not count: contacts {2, 1}, max {0.6, 0.5}, mean {0.4, 0.5}.
  const ContactStatistics statistics = contact_statistics(series.rows());
  EXPECT_EQ(statistics.steps_in_contact, 2);
  EXPECT_DOUBLE_EQ(statistics.contacts.mean, 1.5);
  EXPECT_DOUBLE_EQ(statistics.contacts.std, 0.5);
  EXPECT_NEAR(statistics.max_force_N.mean, 0.55, 1e-15);
  EXPECT_NEAR(statistics.max_force_N.std, 0.05, 1e-15);
  EXPECT_NEAR(statistics.mean_force_N.mean, 0.45, 1e-15);
  EXPECT_EQ(contact_statistics({}).steps_in_contact, 0);
}

TEST(StepRecorders, BeginSizesTheBuffersForTheRunSoThatRecordingDoesNotReallocate) {
  TimeSeriesRecorder series;
  TactileCloudRecorder cloud;
  const std::vector<Contact> one = {contact(2, 0.5)};
  series.record(StepRecord{0.000, one, {}, 0});
  cloud.record(StepRecord{0.000, one, {}, 0});
  series.begin(500);
  cloud.begin(500);
  const TimeSeriesRow* rows = series.rows().data();
  const TactileSample* samples = cloud.cloud().samples.data();
  for (int k = 1; k <= 500; ++k) {
    series.record(StepRecord{0.001 * k, one, {}, 0});
    cloud.record(StepRecord{0.001 * k, one, {}, 0});
  }
  EXPECT_EQ(series.rows().size(), 501u);
  EXPECT_EQ(cloud.cloud().samples.size(), 501u);
  EXPECT_EQ(series.rows().data(), rows);
  EXPECT_EQ(cloud.cloud().samples.data(), samples);
}

TEST(TimeSeriesRecorder, WritesTheCsvAtFinish) {
  const fs::path dir = palpate::testing::fresh_test_dir();
  const fs::path csv = dir / "timeseries.csv";
  TimeSeriesRecorder series(csv);
  const std::vector<Contact> one = {contact(2, 0.5)};
  series.record(StepRecord{0.001, one, {}, -1});
  EXPECT_FALSE(fs::exists(csv));
  series.finish();
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "t,n_contacts,max_force,mean_force,reference_index\n0.001,1,0.5,0.5,-1\n");
}

TEST(TimeSeriesCsv, ReadsBackWhatWasWrittenExactly) {
  const fs::path dir = palpate::testing::fresh_test_dir();
  const std::vector<TimeSeriesRow> rows = {{0.001, 0, 0.0, 0.0, 0}, {0.002, 3, 0.7123456789012345, 0.1 + 0.2, 2},
                                           {1e-3 * 3, 1, 1e-12, 1e-12, -1}};
  write_time_series_csv(rows, dir / "timeseries.csv");
  const std::vector<TimeSeriesRow> back = read_time_series_csv(dir / "timeseries.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].t_s, rows[i].t_s);
    EXPECT_EQ(back[i].n_contacts, rows[i].n_contacts);
    EXPECT_EQ(back[i].max_force_N, rows[i].max_force_N);
    EXPECT_EQ(back[i].mean_force_N, rows[i].mean_force_N);
    EXPECT_EQ(back[i].reference_index, rows[i].reference_index);
  }
}

TEST(TimeSeriesCsv, MalformedFilesAreRejectedNamingFileAndLine) {
  const fs::path dir = palpate::testing::fresh_test_dir();
  const std::string header = "t,n_contacts,max_force,mean_force,reference_index\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"t,n,max\n0,0,0\n", ":1: expected the header"},
      {header + "0,0,0,0,0\n0.001,1,0.5,0.5\n", ":3: expected 5 numbers"},
      {header + "0,1,nan,0.5,0\n", ":2: expected 5 numbers"},
      {header + "0,1,0.5,0.5,0,\n", ":2: expected 5 numbers"},
      {header + "0,one,0.5,0.5,0\n", ":2: expected 5 numbers"},
      {header + "0,-1,0.5,0.5,0\n", ":2: negative contact count or force"},
      {header + "0,1,-0.5,0.5,0\n", ":2: negative contact count or force"},
  };
  for (const auto& [text, message] : cases) {
    const fs::path file = dir / "timeseries.csv";
    std::ofstream(file) << text;
    try {
      static_cast<void>(read_time_series_csv(file));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(static_cast<void>(read_time_series_csv(dir / "missing.csv")), InputError);
}

TEST(TactileCloudRecorder, KeepsEveryContactWithItsTimeAndWritesReadableClouds) {
  const fs::path dir = palpate::testing::fresh_test_dir();
  TactileCloudRecorder recorder({dir / "cloud.pcd", dir / "cloud.ply"});
  const std::vector<Contact> two = {contact(1, 0.2), contact(4, 0.6)};
  recorder.record(StepRecord{0.5, two, {}, 0});
  recorder.record(StepRecord{0.501, {}, {}, 0});
  ASSERT_EQ(recorder.cloud().size(), 2u);
  EXPECT_EQ(recorder.cloud().samples[1].link, 4);
  EXPECT_EQ(recorder.cloud().samples[1].t_s, 0.5);
  recorder.finish();
  for (const char* name : {"cloud.pcd", "cloud.ply"}) {
    const TactileCloud cloud = read_cloud(dir / name);
    ASSERT_EQ(cloud.size(), 2u) << name;
    EXPECT_NEAR(cloud.samples[1].force_N, 0.6, 1e-6) << name;
    EXPECT_EQ(cloud.samples[0].link, 1) << name;
  }
}

TEST(TactileCloudRecorder, WithATaxelSkinKeepsTheTaxelSamplesNotTheContacts) {
  const fs::path dir = palpate::testing::fresh_test_dir();
  TactileCloudRecorder recorder({dir / "cloud.ply"});
  const std::vector<Contact> one = {contact(4, 0.6)};
  const std::vector<TactileSample> taxels = {
      TactileSample{Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::UnitZ(), 0.2, 0.5, 4, 17},
      TactileSample{Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d::UnitZ(), 0.4, 0.5, 4, 18}};
  recorder.record(StepRecord{0.5, one, {}, 0, true, taxels});
  // A step of a taxel skin with nothing that moved records nothing.
  recorder.record(StepRecord{0.501, one, {}, 0, true, {}});
  recorder.finish();
  const TactileCloud cloud = read_cloud(dir / "cloud.ply");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.samples[0].taxel, 17);
  EXPECT_EQ(cloud.samples[1].taxel, 18);
  EXPECT_NEAR(cloud.samples[1].force_N, 0.4, 1e-6);
  EXPECT_EQ(cloud.samples[1].link, 4);
}

}  // namespace
}  // namespace palpate::core
