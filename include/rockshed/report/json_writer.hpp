#pragma once
// A small streaming JSON writer for the reports (no JSON library is on the design
// card). Numbers must be finite: NaN and infinity never reach a report, a non-finite
// number throws. Keys carry their SI unit as a suffix (peak_force_N, time_to_peak_s).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::report {

class JsonWriter {
  public:
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(std::string_view name);

    JsonWriter&
    value(double x); ///< shortest round-trip text; throws std::runtime_error if not finite
    JsonWriter& value(long long x);
    JsonWriter& value(int x) { return value(static_cast<long long>(x)); }
    JsonWriter& value(long x) { return value(static_cast<long long>(x)); }
    JsonWriter& value(std::size_t x) { return value(static_cast<long long>(x)); }
    JsonWriter& value(bool b);
    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& null();

    template <class T> JsonWriter& field(std::string_view name, const T& x) {
        key(name);
        return value(x);
    }
    JsonWriter& field(std::string_view name, const std::string& s) {
        key(name);
        return value(std::string_view(s));
    }
    JsonWriter& string_array(std::string_view name, const std::vector<std::string>& items);

    /// The document, ending with a newline. All containers must be closed.
    std::string str() const;

  private:
    JsonWriter& open(char bracket);
    JsonWriter& close(char bracket);
    void before_value();
    void newline();
    std::string out_;
    std::vector<bool> first_; // one per open container: no element written yet
    bool after_key_ = false;
};

/// JSON string escaping (quotes included).
std::string json_quote(std::string_view s);

} // namespace rockshed::report
