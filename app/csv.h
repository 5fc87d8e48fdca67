#pragma once
/**
 * @file csv.h
 * The run's CSV files (docs/user_guide.md, Output directory): a writer that a resumed run truncates
 * back to its checkpointed size, and a reader of whole columns for the
 * post-processing at the end of a run.
 */
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tsunamix::app
{
  /**
   * A CSV file that rank 0 appends to; its byte size is checkpointed so a
   * resumed run truncates it back and ends exactly as an uninterrupted one.
   */
  class CsvFile
  {
  public:
    /// Open @p path on the root (elsewhere: remember the path only). A new
    /// file (@p resume_size < 0) gets @p header; a resumed one is cut back
    /// to @p resume_size bytes and appended to.
    void open(const std::string &path, const std::string &header, bool root,
              std::int64_t resume_size);
    std::ofstream &stream() { return out; }
    /// Bytes written so far (flushes); -1 where the file is not open.
    std::int64_t size();
    bool is_open() const { return active; }

  private:
    std::string   path;
    std::ofstream out;
    bool          active = false;
  };

  /// One line "t,v0,v1,..." of @p f.
  void write_row(CsvFile &f, double t, const std::vector<double> &v);

  /// The columns of a CSV file with a header line, in file order.
  struct CsvColumns
  {
    std::vector<std::string>         names;
    std::vector<std::vector<double>> data;
    /// The column called @p name, or nullptr.
    const std::vector<double> *find(const std::string &name) const;
  };

  /// Every column of @p file (none if it is missing or empty).
  CsvColumns read_columns(const std::filesystem::path &file);
} // namespace tsunamix::app
