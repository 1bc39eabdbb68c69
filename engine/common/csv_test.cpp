#include "engine/common/csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

namespace felis {
namespace {

namespace fs = std::filesystem;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("felis_csv_test_" + name);
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

TEST(AppendCsvRow, NamesAndExactNumbers) {
  std::string text;
  append_csv_row(text, {"t", "x"});
  const double row[2] = {0.1 + 0.2, 2.0};
  append_csv_row(text, row, 2);
  EXPECT_EQ(text, "t,x\n0.30000000000000004,2\n");
}

TEST(CsvTable, WhatWasWrittenReadsBack) {
  std::string text;
  append_csv_row(text, {"t", "F1", "F2"});
  const double rows[2][3] = {{0.0, 1.0 / 3.0, -2.5e-7}, {0.005, 1e300, 0.0}};
  for (const auto& row : rows) append_csv_row(text, row, 3);
  const CsvTable table = CsvTable::read(write_file("round_trip.csv", text));
  EXPECT_EQ(table.header(), (std::vector<std::string>{"t", "F1", "F2"}));
  ASSERT_EQ(table.rows(), 2u);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(table.number(r, c), rows[r][c]);
}

TEST(CsvTable, TrimsFieldsSkipsBlankLinesFindsColumns) {
  const CsvTable table = CsvTable::read(write_file("trim.csv", "\"a\", b ,c\r\n\n1, 2,3\n"));
  EXPECT_EQ(table.header(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(table.column("b"), 1u);
  EXPECT_EQ(table.number(0, 1), 2.0);
  EXPECT_THROW(table.column("d"), std::runtime_error);
}

TEST(CsvTable, ErrorsNameFileAndLine) {
  const fs::path file = write_file("bad.csv", "F1,F2\n1,2\n\n3,x\n4\n");
  const CsvTable table = CsvTable::read(file);
  try {
    table.number(1, 1);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":4: expected a number in column 'F2', got 'x'");
  }
  try {
    table.number(2, 1);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":5: no field for column 'F2'");
  }
  EXPECT_THROW(CsvTable::read(write_file("empty.csv", "")), std::runtime_error);
  EXPECT_THROW(CsvTable::read("/nonexistent/felis.csv"), std::runtime_error);
}

TEST(CsvTable, ReadHeaderOnly) {
  EXPECT_EQ(CsvTable::read_header(write_file("header.csv", "t,x\nnot,read\n")),
            (std::vector<std::string>{"t", "x"}));
}

}  // namespace
}  // namespace felis
