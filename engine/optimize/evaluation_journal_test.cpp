#include "engine/optimize/evaluation_journal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

namespace felis::optimize {
namespace {

std::filesystem::path fresh_file(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "felis_journal_test";
  std::filesystem::create_directories(folder);
  const auto file = folder / name;
  std::filesystem::remove(file);
  return file;
}

TEST(JournalRecord, RoundTripsExactly) {
  // 0.1 has no finite binary expansion; the denormal and -0 test the extremes of %a.
  const std::vector<double> x{0.1, -0.0, 4.9e-324, 1.0 / 3.0};
  const std::vector<double> f{std::nextafter(1.0, 2.0), -1e300, 7.0};
  const std::string line = format_journal_record(x, f);
  ASSERT_EQ(line.back(), '\n');
  const auto parsed = parse_journal_record(line.substr(0, line.size() - 1), x.size(), f.size());
  ASSERT_TRUE(parsed.has_value());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(std::signbit(parsed->first[i]), std::signbit(x[i]));
    EXPECT_EQ(parsed->first[i], x[i]);
  }
  ASSERT_EQ(parsed->second.size(), f.size());
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_EQ(parsed->second[k], f[k]);
}

TEST(JournalRecord, RejectsTornAndWrongSizedLines) {
  const std::string line = format_journal_record({0.5, 0.25}, {1.0, 2.0});
  EXPECT_FALSE(parse_journal_record(line.substr(0, line.size() - 3), 2, 2).has_value());
  EXPECT_FALSE(parse_journal_record(line.substr(0, 10), 2, 2).has_value());
  EXPECT_FALSE(parse_journal_record(line.substr(0, line.size() - 1), 3, 2).has_value());
  EXPECT_FALSE(parse_journal_record(line.substr(0, line.size() - 1), 2, 3).has_value());
  EXPECT_TRUE(parse_journal_record(line.substr(0, line.size() - 1), 2, 2).has_value());
}

TEST(EvaluationJournal, FindsWhatWasAppendedAndSurvivesReopening) {
  const auto file = fresh_file("reopen.journal");
  {
    EvaluationJournal journal(file, 2, 2, false);
    journal.append({0.5, 0.25}, {1.0, 2.0});
    journal.append({0.75, 0.125}, {3.0, 4.0});
    ASSERT_TRUE(journal.find({0.5, 0.25}).has_value());
    EXPECT_EQ((*journal.find({0.75, 0.125}))[1], 4.0);
    EXPECT_FALSE(journal.find({0.5, 0.2500000001}).has_value());
  }
  EvaluationJournal reopened(file, 2, 2, true);
  EXPECT_EQ(reopened.size(), 2u);
  EXPECT_EQ((*reopened.find({0.5, 0.25}))[0], 1.0);
}

TEST(EvaluationJournal, DropsATornLastRecordAndKeepsAppending) {
  const auto file = fresh_file("torn.journal");
  {
    std::ofstream out(file, std::ios::binary);
    out << format_journal_record({0.5, 0.25}, {1.0, 2.0});
    const std::string second = format_journal_record({0.75, 0.125}, {3.0, 4.0});
    out << second.substr(0, second.size() / 2);  // as a kill -9 mid-write leaves it
  }
  {
    EvaluationJournal journal(file, 2, 2, true);
    EXPECT_EQ(journal.size(), 1u);
    journal.append({0.875, 0.0625}, {5.0, 6.0});
  }
  EvaluationJournal reopened(file, 2, 2, true);
  EXPECT_EQ(reopened.size(), 2u);
  EXPECT_TRUE(reopened.find({0.875, 0.0625}).has_value());
}

TEST(EvaluationJournal, ClearEmptiesFileAndMemory) {
  const auto file = fresh_file("clear.journal");
  {
    EvaluationJournal journal(file, 1, 2, false);
    journal.append({0.5}, {1.0, 2.0});
    journal.clear();
    EXPECT_EQ(journal.size(), 0u);
  }
  EXPECT_EQ(std::filesystem::file_size(file), 0u);
  EXPECT_EQ(EvaluationJournal(file, 1, 2, true).size(), 0u);
}

TEST(EvaluationJournal, FreshStartIgnoresAnOldFile) {
  const auto file = fresh_file("fresh.journal");
  { EvaluationJournal(file, 1, 2, false).append({0.5}, {1.0, 2.0}); }
  EXPECT_EQ(EvaluationJournal(file, 1, 2, false).size(), 0u);
}

}  // namespace
}  // namespace felis::optimize
