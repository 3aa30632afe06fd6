#pragma once
// The values vtt sends, as JSON, written field by field from the plain structs: independent of
// the .msg specs and of any decoder, so the oracles (the npm decoders, vtt's own dynamic decoder)
// are compared against what the C++ side holds. Field names and order are the .msg files'.
// Floats: shortest round-trip text; float32 fields widened exactly to double; inf/nan as strings.
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::test {

class Json {
 public:
  Json& begin() { return open('{'); }
  Json& end() { return close('}'); }
  Json& key(std::string_view k) {
    comma();
    string(k);
    out_ += ':';
    fresh_ = true;
    return *this;
  }
  Json& value(double v) {
    comma();
    if (std::isnan(v)) {
      out_ += "\"nan\"";
    } else if (std::isinf(v)) {
      out_ += v > 0 ? "\"inf\"" : "\"-inf\"";
    } else {
      std::array<char, 32> buf{};
      const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
      out_.append(buf.data(), r.ptr);
    }
    return *this;
  }
  Json& value(float v) { return value(static_cast<double>(v)); }
  Json& value(std::int64_t v) { return raw(std::to_string(v)); }
  Json& value(std::uint64_t v) { return raw(std::to_string(v)); }
  Json& value(std::int32_t v) { return raw(std::to_string(v)); }
  Json& value(std::uint32_t v) { return raw(std::to_string(v)); }
  Json& value(std::uint8_t v) { return raw(std::to_string(v)); }
  Json& value(bool v) { return raw(v ? "true" : "false"); }
  Json& value(const char* s) { return value(std::string_view(s)); }  // not the bool overload
  Json& value(std::string_view s) {
    comma();
    string(s);
    return *this;
  }
  Json& begin_array() { return open('['); }
  Json& end_array() { return close(']'); }
  template <class T, class F>
  Json& array(const std::vector<T>& items, F each) {
    begin_array();
    for (const auto& item : items) {
      each(*this, item);
    }
    return end_array();
  }
  const std::string& str() const { return out_; }

 private:
  Json& raw(const std::string& s) {
    comma();
    out_ += s;
    return *this;
  }
  Json& open(char c) {
    comma();
    out_ += c;
    fresh_ = true;
    return *this;
  }
  Json& close(char c) {
    out_ += c;
    fresh_ = false;
    return *this;
  }
  void comma() {
    if (!fresh_) {
      out_ += ',';
    }
    fresh_ = false;
  }
  void string(std::string_view s) {
    static constexpr char kHex[] = "0123456789abcdef";
    out_ += '"';
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (u < 0x20) {
        out_ += "\\u00";
        out_ += kHex[u >> 4U];
        out_ += kHex[u & 0xFU];
      } else {
        out_ += c;
      }
    }
    out_ += '"';
  }
  std::string out_;
  bool fresh_ = true;
};

// clang-format off
inline void put(Json& j, const msg::Time& m) { j.begin().key("sec").value(m.sec).key("nanosec").value(m.nanosec).end(); }
inline void put(Json& j, const msg::Duration& m) { j.begin().key("sec").value(m.sec).key("nanosec").value(m.nanosec).end(); }
inline void put(Json& j, const msg::Header& m) { j.begin().key("stamp"); put(j, m.stamp); j.key("frame_id").value(m.frame_id).end(); }
inline void put(Json& j, const msg::ColorRGBA& m) { j.begin().key("r").value(m.r).key("g").value(m.g).key("b").value(m.b).key("a").value(m.a).end(); }
inline void put(Json& j, const msg::Point& m) { j.begin().key("x").value(m.x).key("y").value(m.y).key("z").value(m.z).end(); }
inline void put(Json& j, const msg::Vector3& m) { j.begin().key("x").value(m.x).key("y").value(m.y).key("z").value(m.z).end(); }
inline void put(Json& j, const msg::Quaternion& m) { j.begin().key("x").value(m.x).key("y").value(m.y).key("z").value(m.z).key("w").value(m.w).end(); }
inline void put(Json& j, const msg::Pose& m) { j.begin().key("position"); put(j, m.position); j.key("orientation"); put(j, m.orientation); j.end(); }
inline void put(Json& j, const msg::PoseStamped& m) { j.begin().key("header"); put(j, m.header); j.key("pose"); put(j, m.pose); j.end(); }
inline void put(Json& j, const msg::Twist& m) { j.begin().key("linear"); put(j, m.linear); j.key("angular"); put(j, m.angular); j.end(); }
inline void put(Json& j, const msg::TwistStamped& m) { j.begin().key("header"); put(j, m.header); j.key("twist"); put(j, m.twist); j.end(); }
// clang-format on

template <class T>
void put_each(Json& j, const std::vector<T>& items) {
  j.array(items, [](Json& jj, const T& item) { put(jj, item); });
}
inline void put_bytes(Json& j, const std::vector<std::uint8_t>& bytes) {
  j.array(bytes, [](Json& jj, std::uint8_t b) { jj.value(b); });
}

inline void put(Json& j, const msg::Path& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("poses");
  put_each(j, m.poses);
  j.end();
}
inline void put(Json& j, const msg::CompressedImage& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("format").value(m.format).key("data");
  put_bytes(j, m.data);
  j.end();
}
inline void put(Json& j, const msg::UVCoordinate& m) {
  j.begin().key("u").value(m.u).key("v").value(m.v).end();
}
inline void put(Json& j, const msg::MeshFile& m) {
  j.begin().key("filename").value(m.filename).key("data");
  put_bytes(j, m.data);
  j.end();
}
inline void put(Json& j, const msg::Marker& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("ns").value(m.ns).key("id").value(m.id).key("type").value(m.type);
  j.key("action").value(m.action).key("pose");
  put(j, m.pose);
  j.key("scale");
  put(j, m.scale);
  j.key("color");
  put(j, m.color);
  j.key("lifetime");
  put(j, m.lifetime);
  j.key("frame_locked").value(m.frame_locked).key("points");
  put_each(j, m.points);
  j.key("colors");
  put_each(j, m.colors);
  j.key("texture_resource").value(m.texture_resource).key("texture");
  put(j, m.texture);
  j.key("uv_coordinates");
  put_each(j, m.uv_coordinates);
  j.key("text").value(m.text).key("mesh_resource").value(m.mesh_resource).key("mesh_file");
  put(j, m.mesh_file);
  j.key("mesh_use_embedded_materials").value(m.mesh_use_embedded_materials).end();
}
inline void put(Json& j, const msg::MarkerArray& m) {
  j.begin().key("markers");
  put_each(j, m.markers);
  j.end();
}
inline void put(Json& j, const msg::KeyValue& m) {
  j.begin().key("key").value(m.key).key("value").value(m.value).end();
}
inline void put(Json& j, const msg::DiagnosticStatus& m) {
  j.begin().key("level").value(m.level).key("name").value(m.name).key("message").value(m.message);
  j.key("hardware_id").value(m.hardware_id).key("values");
  put_each(j, m.values);
  j.end();
}
inline void put(Json& j, const msg::Log& m) {
  j.begin().key("stamp");
  put(j, m.stamp);
  j.key("level").value(m.level).key("name").value(m.name).key("msg").value(m.msg);
  j.key("file").value(m.file).key("function").value(m.function).key("line").value(m.line).end();
}
inline void put(Json& j, const msg::DiagnosticArray& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("status");
  put_each(j, m.status);
  j.end();
}
inline void put(Json& j, const msg::Gid& m) {
  j.begin().key("data").begin_array();
  for (const auto b : m.data) {
    j.value(b);
  }
  j.end_array().end();
}
inline void put(Json& j, const msg::NodeEntitiesInfo& m) {
  j.begin().key("node_namespace").value(m.node_namespace).key("node_name").value(m.node_name);
  j.key("reader_gid_seq");
  put_each(j, m.reader_gid_seq);
  j.key("writer_gid_seq");
  put_each(j, m.writer_gid_seq);
  j.end();
}
inline void put(Json& j, const msg::ParticipantEntitiesInfo& m) {
  j.begin().key("gid");
  put(j, m.gid);
  j.key("node_entities_info_seq");
  put_each(j, m.node_entities_info_seq);
  j.end();
}

// vtt_msgs
inline void put(Json& j, const msg::Interval& m) {
  j.begin().key("lower").value(m.lower).key("upper").value(m.upper).end();
}
inline void put(Json& j, const msg::StateBox& m) {
  j.begin().key("x");
  put(j, m.x);
  j.key("y");
  put(j, m.y);
  j.key("theta");
  put(j, m.theta);
  j.end();
}
inline void put(Json& j, const msg::PlanarBox& m) {
  j.begin().key("x");
  put(j, m.x);
  j.key("y");
  put(j, m.y);
  j.end();
}
inline void put(Json& j, const msg::FlatOutputBox& m) {
  j.begin().key("z1");
  put(j, m.z1);
  j.key("z2");
  put(j, m.z2);
  j.key("dz1");
  put(j, m.dz1);
  j.key("dz2");
  put(j, m.dz2);
  j.end();
}
inline void put(Json& j, const msg::TubeBox& m) {
  j.begin().key("time");
  put(j, m.time);
  j.key("state");
  put(j, m.state);
  j.key("flat");
  put(j, m.flat);
  j.end();
}
inline void put(Json& j, const msg::Tube& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("plan_id").value(m.plan_id).key("workspace");
  put(j, m.workspace);
  j.key("obstacles");
  put_each(j, m.obstacles);
  j.key("initial");
  put(j, m.initial);
  j.key("goal");
  put(j, m.goal);
  j.key("boxes");
  put_each(j, m.boxes);
  j.end();
}
inline void put(Json& j, const msg::StateEnclosure& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("seq").value(m.seq).key("box");
  put(j, m.box);
  j.end();
}
inline void put(Json& j, const msg::TimedStateBox& m) {
  j.begin().key("time");
  put(j, m.time);
  j.key("box");
  put(j, m.box);
  j.end();
}
inline void put(Json& j, const msg::Command& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("seq").value(m.seq).key("plan_id").value(m.plan_id).key("v").value(m.v);
  j.key("u").value(m.u).key("start");
  put(j, m.start);
  j.key("horizon");
  put(j, m.horizon);
  j.key("target_box").value(m.target_box).key("enclosure");
  put_each(j, m.enclosure);
  j.end();
}
inline void put(Json& j, const msg::StateStamped& m) {
  j.begin().key("header");
  put(j, m.header);
  j.key("x").value(m.x).key("y").value(m.y).key("theta").value(m.theta).end();
}

template <class T>
std::string expected_json(const T& m) {
  Json j;
  put(j, m);
  return j.str();
}

}  // namespace vtt::test
