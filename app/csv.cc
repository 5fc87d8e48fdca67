#include "app/csv.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace tsunamix::app
{
  void CsvFile::open(const std::string &p, const std::string &header, const bool root,
                     const std::int64_t resume_size)
  {
    path = p;
    if (!root)
      return;
    if (resume_size >= 0)
      {
        if (fs::exists(path))
          fs::resize_file(path, static_cast<std::uintmax_t>(resume_size));
        out.open(path, std::ios::app);
      }
    else
      {
        out.open(path, std::ios::trunc);
        out << header << "\n";
      }
    out << std::setprecision(10);
    active = true;
  }

  std::int64_t CsvFile::size()
  {
    if (!active)
      return -1;
    out.flush();
    return static_cast<std::int64_t>(fs::file_size(path));
  }

  void write_row(CsvFile &f, const double t, const std::vector<double> &v)
  {
    auto &o = f.stream();
    o << t;
    for (const double x : v)
      o << "," << x;
    o << "\n";
  }

  const std::vector<double> *CsvColumns::find(const std::string &name) const
  {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? nullptr : &data[static_cast<std::size_t>(it - names.begin())];
  }

  CsvColumns read_columns(const fs::path &file)
  {
    CsvColumns    out;
    std::ifstream in(file);
    std::string   line;
    if (!std::getline(in, line))
      return out;
    std::stringstream h(line);
    for (std::string c; std::getline(h, c, ',');)
      out.names.push_back(c);
    out.data.resize(out.names.size());
    while (std::getline(in, line))
      {
        std::stringstream r(line);
        std::string       c;
        for (std::size_t k = 0; k < out.names.size() && std::getline(r, c, ','); ++k)
          out.data[k].push_back(std::stod(c));
      }
    return out;
  }
} // namespace tsunamix::app
