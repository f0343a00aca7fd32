// `cellframe ls`: the command group, and the program model as text (see ls_common.hpp).

#include "ls_common.hpp"

#include <cellframe/core/error.hpp>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <iostream>
#include <memory>
#include <string_view>

namespace cellframe::cli {

void add_ls_commands(CLI::App& app, Action& action) {
    CLI::App* ls = app.add_subcommand(
        "ls", "FANUC .LS programs: show, shift, tool-shift, transfer to another cell, to-joint, to-cartesian");
    ls->require_subcommand(0, 1);
    add_ls_info_command(*ls, action);
    add_ls_edit_commands(*ls, action);
    add_ls_transfer_command(*ls, action);
    add_ls_representation_commands(*ls, action);
    add_ls_compensate_command(*ls, action);
}

fanuc::Program& keep_until_exit(fanuc::Program&& program) {
    // a vector reached from a static pointer: reachable at exit, never destroyed
    static auto* const kept = new std::vector<std::unique_ptr<fanuc::Program>>();
    kept->push_back(std::make_unique<fanuc::Program>(std::move(program)));
    return *kept->back();
}

PositionIndex::PositionIndex(const fanuc::Program& program) {
    by_number_.reserve(program.positions.size());
    for (const auto& p : program.positions) by_number_.emplace_back(p.number, &p);
    // stable: of two positions with one number (the reader refuses that), the first in file order;
    // most programs list their points in order, which needs no sort
    const auto by_number = [](const auto& a, const auto& b) { return a.first < b.first; };
    if (!std::is_sorted(by_number_.begin(), by_number_.end(), by_number)) {
        std::stable_sort(by_number_.begin(), by_number_.end(), by_number);
    }
}

const fanuc::Position* PositionIndex::find(int number) const noexcept {
    // a report looks its points up in file order: the entry found last, or the next one, first
    if (hint_ < by_number_.size() && by_number_[hint_].first == number) return by_number_[hint_].second;
    if (hint_ + 1 < by_number_.size() && by_number_[hint_ + 1].first == number) return by_number_[++hint_].second;
    const auto it = std::lower_bound(by_number_.begin(), by_number_.end(), number,
                                     [](const auto& entry, int n) { return entry.first < n; });
    if (it == by_number_.end() || it->first != number) return nullptr;
    hint_ = static_cast<std::size_t>(it - by_number_.begin());
    return it->second;
}

namespace {

std::string point_name_of(const fanuc::Position* p, int number) {
    std::string s = "P[" + std::to_string(number);
    if (p != nullptr && p->comment) s += ":\"" + printable(*p->comment) + "\"";
    return s + "]";
}

}  // namespace

std::string point_name(const fanuc::Program& program, int number) {
    return point_name_of(program.find_position(number), number);
}

std::string point_name(const fanuc::Position& position) { return point_name_of(&position, position.number); }

std::string point_name(const PositionIndex& index, int number) { return point_name_of(index.find(number), number); }

std::string offset_text(const fanuc::MotionOffset& offset) {
    std::string s;
    switch (offset.kind) {
        case fanuc::MotionOffset::Kind::Offset: s = "Offset"; break;
        case fanuc::MotionOffset::Kind::ToolOffset: s = "Tool_Offset"; break;
        case fanuc::MotionOffset::Kind::VisionOffset: s = "VOFFSET"; break;
    }
    if (offset.reg) s += "," + printable(offset.reg->text);
    return s;
}

StdoutBuffer::StdoutBuffer()
    : data_(std::make_unique_for_overwrite<char[]>(block_size + slack)),
      capacity_(block_size + slack),
      end_(data_.get()),
      limit_(data_.get() + capacity_),
      flush_at_(data_.get() + block_size) {}

void StdoutBuffer::flush() {
    const auto n = end_ - data_.get();
    if (n == 0) return;
    std::cout.write(data_.get(), n);
    flushed_ += static_cast<std::size_t>(n);
    end_ = data_.get();
}

void StdoutBuffer::make_room(std::size_t n) {
    flush();
    if (n <= capacity_) return;
    data_ = std::make_unique_for_overwrite<char[]>(n);
    capacity_ = n;
    end_ = data_.get();
    limit_ = data_.get() + capacity_;
    flush_at_ = data_.get() + std::min(block_size, capacity_);
}

StdoutBuffer& StdoutBuffer::append_long(std::string_view s) {
    flush();
    if (s.size() >= block_size) {
        std::cout.write(s.data(), static_cast<std::streamsize>(s.size()));
        flushed_ += s.size();
        return *this;
    }
    return *this << s;
}

StdoutBuffer& StdoutBuffer::spaces(std::size_t n) {
    return put(n, [n](char* p) { return std::fill_n(p, n, ' '); });
}

StdoutBuffer& StdoutBuffer::number(double v, int width, int decimals) {
    return put(number_max_chars(width), [=](char* p) { return write_number(p, v, width, decimals); });
}

StdoutBuffer& StdoutBuffer::xyzwpr(const Xyzwpr& v) {
    return put(xyzwpr_text_max_chars(), [&v](char* p) { return write_xyzwpr_text(p, v); });
}

namespace {

/// Printable ASCII (0x20-0x7E): what printable() leaves as it is.
bool plain_ascii(std::string_view text) noexcept {
    return std::all_of(text.begin(), text.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u < 0x7f;
    });
}

}  // namespace

void append_printable(StdoutBuffer& out, std::string_view text) {
    if (plain_ascii(text)) {
        out << text;
    } else {
        out << printable(text);
    }
}

void append_offset_text(StdoutBuffer& out, const fanuc::MotionOffset& offset) {
    switch (offset.kind) {
        case fanuc::MotionOffset::Kind::Offset: out << "Offset"; break;
        case fanuc::MotionOffset::Kind::ToolOffset: out << "Tool_Offset"; break;
        case fanuc::MotionOffset::Kind::VisionOffset: out << "VOFFSET"; break;
    }
    if (offset.reg) append_printable(out << ",", offset.reg->text);
}

void append_point_name(StdoutBuffer& out, const fanuc::Position* position, int number, std::size_t width) {
    const std::string_view comment =
        position != nullptr && position->comment ? std::string_view(*position->comment) : std::string_view();
    const bool has_comment = position != nullptr && position->comment.has_value();
    // printable() leaves printable ASCII as it is; anything else (and a name longer than a
    // block's slack) goes through it
    constexpr std::size_t longest = 256;
    const bool plain = comment.size() <= longest && plain_ascii(comment);
    if (!plain) {
        const std::string name = point_name(*position);
        out << name;
        if (name.size() < width) out.spaces(width - name.size());
        return;
    }
    out.put(std::max(longest + 32, width), [&](char* first) {
        char* p = first;
        *p++ = 'P';
        *p++ = '[';
        p = std::to_chars(p, p + 12, number).ptr;
        if (has_comment) {
            *p++ = ':';
            *p++ = '"';
            if (!comment.empty()) std::memcpy(p, comment.data(), comment.size());
            p += comment.size();
            *p++ = '"';
        }
        *p++ = ']';
        const auto n = static_cast<std::size_t>(p - first);
        return n < width ? std::fill_n(p, width - n, ' ') : p;
    });
}

std::size_t count_motions(const fanuc::Program& program, char type) {
    std::size_t n = 0;
    for (const auto& ins : program.instructions) {
        if (ins.motion && static_cast<char>(ins.motion->type) == type) ++n;
    }
    return n;
}

std::array<std::size_t, 4> count_motion_types(const fanuc::Program& program) {
    std::array<std::size_t, 4> n{};
    for (const auto& ins : program.instructions) {
        if (!ins.motion) continue;
        switch (static_cast<char>(ins.motion->type)) {
            case 'J': ++n[0]; break;
            case 'L': ++n[1]; break;
            case 'C': ++n[2]; break;
            case 'A': ++n[3]; break;
            default: break;
        }
    }
    return n;
}

std::string unit_text(fanuc::AxisUnit unit) { return unit == fanuc::AxisUnit::Mm ? "mm" : "deg"; }

std::vector<fanuc::NumberRange> parse_points_option(std::string_view text) {
    try {
        return fanuc::parse_point_numbers(text);
    } catch (const Error& e) {
        throw UsageError(std::string("--points: ") + e.what());
    }
}

}  // namespace cellframe::cli
