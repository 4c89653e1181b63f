#pragma once
/// tests/support/vtk_reader.hpp — reads back the VTK XML files gyrosim writes (raw appended data,
/// UInt64 block headers), independently of the writer: the XML is parsed with regular expressions as
/// the VTK file format document describes it, each DataArray's block found at its offset after the
/// '_' that opens the appended data, and its byte count checked against its type and size.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gyro::test {

struct VtkFileRead {
  std::string type;                                       // VTKFile type: ImageData, PolyData
  std::map<std::string, std::string> attributes;          // of the ImageData / Piece elements (merged)
  std::map<std::string, int> components;                  // by array name
  std::map<std::string, std::vector<float>> floats;       // Float32 arrays
  std::map<std::string, std::vector<std::int32_t>> ints;  // Int32 arrays
};

inline std::map<std::string, std::string> xml_attributes(const std::string& element) {
  std::map<std::string, std::string> a;
  const std::regex attr(R"re((\w+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(element.begin(), element.end(), attr); it != std::sregex_iterator();
       ++it)
    a[(*it)[1]] = (*it)[2];
  return a;
}

inline VtkFileRead read_vtk_xml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  const std::size_t appended = all.find("<AppendedData encoding=\"raw\">");
  if (appended == std::string::npos) throw std::runtime_error(path + ": no raw appended data");
  const std::size_t start = all.find('_', appended);
  if (start == std::string::npos) throw std::runtime_error(path + ": no '_' before the data");
  const std::string head = all.substr(0, appended);
  VtkFileRead r;
  std::smatch m;
  if (!std::regex_search(head, m, std::regex(R"re(<VTKFile([^>]*)>)re")))
    throw std::runtime_error(path + ": no VTKFile element");
  const auto file_attr = xml_attributes(m[1]);
  r.type = file_attr.at("type");
  if (file_attr.at("byte_order") != "LittleEndian" || file_attr.at("header_type") != "UInt64")
    throw std::runtime_error(path + ": not little endian with UInt64 headers");
  for (const char* el : {"ImageData", "Piece"})
    if (std::regex_search(head, m, std::regex(std::string("<") + el + R"re(\s([^>]*)>)re")))
      for (const auto& [k, v] : xml_attributes(m[1])) r.attributes[k] = v;
  const std::regex array(R"re(<DataArray([^>]*)/>)re");
  for (auto it = std::sregex_iterator(head.begin(), head.end(), array); it != std::sregex_iterator(); ++it) {
    const auto a = xml_attributes((*it)[1]);
    const std::size_t at = start + 1 + std::stoull(a.at("offset"));
    std::uint64_t bytes = 0;
    if (at + sizeof bytes > all.size()) throw std::runtime_error(path + ": offset past the end");
    std::memcpy(&bytes, all.data() + at, sizeof bytes);
    if (at + sizeof bytes + bytes > all.size()) throw std::runtime_error(path + ": block past the end");
    const char* data = all.data() + at + sizeof bytes;
    const std::string& name = a.at("Name");
    r.components[name] = std::stoi(a.at("NumberOfComponents"));
    if (a.at("type") == "Float32") {
      std::vector<float> v(bytes / 4);
      std::memcpy(v.data(), data, bytes);
      r.floats[name] = std::move(v);
    } else if (a.at("type") == "Int32") {
      std::vector<std::int32_t> v(bytes / 4);
      std::memcpy(v.data(), data, bytes);
      r.ints[name] = std::move(v);
    } else {
      throw std::runtime_error(path + ": unexpected type " + a.at("type"));
    }
  }
  return r;
}

}  // namespace gyro::test
