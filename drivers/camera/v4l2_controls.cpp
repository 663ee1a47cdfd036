// SPDX-License-Identifier: Apache-2.0
// Control enumeration (QUERY_EXT_CTRL / QUERYCTRL / QUERYMENU) and S_EXT_CTRLS / S_CTRL.
#include "drivers/camera/v4l2_controls.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>

#include "drivers/camera/v4l2_device.h"

namespace rangefinder::drivers {
namespace {

void readMenu(Sys& sys, int fd, ControlInfo& c) {
    if (c.type != V4L2_CTRL_TYPE_MENU && c.type != V4L2_CTRL_TYPE_INTEGER_MENU)
        return;
    for (std::int64_t i = c.minimum; i <= c.maximum && i - c.minimum < 64; ++i) {
        v4l2_querymenu m{};
        m.id = c.id;
        m.index = static_cast<std::uint32_t>(i);
        if (!v4l2Ioctl(sys, fd, VIDIOC_QUERYMENU, &m, "VIDIOC_QUERYMENU", ""))
            continue; // menus may have holes
        c.menu.emplace_back(i, c.type == V4L2_CTRL_TYPE_MENU ? controlName(driverString(m.name))
                                                             : std::to_string(m.value));
    }
}

bool listable(std::uint32_t type, std::uint32_t flags) {
    return type != V4L2_CTRL_TYPE_CTRL_CLASS && !(flags & V4L2_CTRL_FLAG_DISABLED);
}

// v4l2_query_ext_ctrl and v4l2_queryctrl have the same fields (of different widths).
template <typename Query> ControlInfo infoOf(const Query& q) {
    ControlInfo c;
    c.id = q.id;
    c.label = driverString(q.name);
    c.name = controlName(c.label);
    c.type = q.type;
    c.minimum = q.minimum;
    c.maximum = q.maximum;
    c.step = q.step ? static_cast<std::int64_t>(q.step) : 1;
    c.defaultValue = q.default_value;
    c.flags = q.flags;
    return c;
}

tl::expected<std::vector<ControlInfo>, SysError> listExt(Sys& sys, int fd, std::string_view node) {
    std::vector<ControlInfo> out;
    v4l2_query_ext_ctrl q{};
    q.id = V4L2_CTRL_FLAG_NEXT_CTRL;
    for (int guard = 0; guard < 4096; ++guard) {
        auto r = v4l2Ioctl(sys, fd, VIDIOC_QUERY_EXT_CTRL, &q, "VIDIOC_QUERY_EXT_CTRL", node);
        if (!r) {
            if (r.error().err == EINVAL && guard > 0)
                break; // the end of the list
            return tl::unexpected(r.error());
        }
        if (listable(q.type, q.flags) && q.type < V4L2_CTRL_COMPOUND_TYPES)
            out.push_back(infoOf(q));
        q.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
    }
    return out;
}

tl::expected<std::vector<ControlInfo>, SysError> listLegacy(Sys& sys, int fd,
                                                            std::string_view node) {
    std::vector<ControlInfo> out;
    v4l2_queryctrl q{};
    q.id = V4L2_CTRL_FLAG_NEXT_CTRL;
    for (int guard = 0; guard < 4096; ++guard) {
        auto r = v4l2Ioctl(sys, fd, VIDIOC_QUERYCTRL, &q, "VIDIOC_QUERYCTRL", node);
        if (!r) {
            if (r.error().err == EINVAL)
                break;
            return tl::unexpected(r.error());
        }
        if (listable(q.type, q.flags))
            out.push_back(infoOf(q));
        q.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
    }
    return out;
}

// Names kernels before 5.x gave the controls the settings use.
constexpr std::pair<std::string_view, std::string_view> kAliases[] = {
    {"exposure_auto", "auto_exposure"},
    {"exposure_absolute", "exposure_time_absolute"},
    {"white_balance_temperature_auto", "white_balance_automatic"},
};

} // namespace

std::string controlName(std::string_view label) {
    std::string s;
    bool underscore = false;
    for (const char ch : label) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isalnum(c)) {
            if (underscore)
                s += '_';
            underscore = false;
            s += static_cast<char>(std::tolower(c));
        } else if (!s.empty()) {
            underscore = true;
        }
    }
    return s;
}

tl::expected<std::vector<ControlInfo>, std::string> listControls(Sys& sys, int fd,
                                                                 std::string_view node) {
    auto ext = listExt(sys, fd, node);
    if (!ext && (ext.error().err == ENOTTY || ext.error().err == EINVAL))
        ext = listLegacy(sys, fd, node);
    if (!ext)
        return tl::unexpected(ext.error().message);
    for (ControlInfo& c : *ext)
        readMenu(sys, fd, c);
    return *ext;
}

const ControlInfo* findControl(const std::vector<ControlInfo>& controls,
                               const ControlRequest& request) {
    auto byId = [&](std::uint32_t id) -> const ControlInfo* {
        auto it = std::find_if(controls.begin(), controls.end(),
                               [&](const ControlInfo& c) { return c.id == id; });
        return it == controls.end() ? nullptr : &*it;
    };
    if (request.id != 0)
        return byId(request.id);
    std::string name = controlName(request.name);
    for (const auto& [old, current] : kAliases)
        if (name == old)
            name = current;
    auto it = std::find_if(controls.begin(), controls.end(),
                           [&](const ControlInfo& c) { return c.name == name; });
    return it == controls.end() ? nullptr : &*it;
}

tl::expected<std::int64_t, std::string> controlValue(const ControlInfo& control,
                                                     std::string_view value) {
    if (control.flags & V4L2_CTRL_FLAG_READ_ONLY)
        return tl::unexpected(control.name + " is read-only");
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || ptr != value.data() + value.size()) {
        const std::string wanted = controlName(value);
        auto it = std::find_if(control.menu.begin(), control.menu.end(),
                               [&](const auto& entry) { return entry.second == wanted; });
        if (it == control.menu.end()) {
            std::string choices;
            for (const auto& [index, entry] : control.menu)
                choices += (choices.empty() ? "" : ", ") + entry;
            return tl::unexpected(control.name + ": '" + std::string(value) +
                                  "' is neither a number nor one of its menu entries" +
                                  (choices.empty() ? "" : " (" + choices + ")"));
        }
        return it->first;
    }
    if (control.type == V4L2_CTRL_TYPE_BOOLEAN)
        v = v ? 1 : 0;
    if (!control.menu.empty() && std::none_of(control.menu.begin(), control.menu.end(),
                                              [&](const auto& entry) { return entry.first == v; }))
        return tl::unexpected(control.name + ": " + std::to_string(v) +
                              " is not one of its menu entries");
    return std::clamp(v, control.minimum, control.maximum);
}

tl::expected<void, std::string> setControl(Sys& sys, int fd, std::string_view node,
                                           const ControlInfo& control, std::int64_t value) {
    v4l2_ext_control c{};
    c.id = control.id;
    if (control.type == V4L2_CTRL_TYPE_INTEGER64)
        c.value64 = value;
    else
        c.value = static_cast<std::int32_t>(value);
    v4l2_ext_controls list{};
    list.which = V4L2_CTRL_WHICH_CUR_VAL;
    list.count = 1;
    list.controls = &c;
    auto r =
        v4l2Ioctl(sys, fd, VIDIOC_S_EXT_CTRLS, &list, "VIDIOC_S_EXT_CTRLS " + control.name, node);
    if (!r && r.error().err == ENOTTY && control.type != V4L2_CTRL_TYPE_INTEGER64) {
        v4l2_control old{};
        old.id = control.id;
        old.value = static_cast<std::int32_t>(value);
        r = v4l2Ioctl(sys, fd, VIDIOC_S_CTRL, &old, "VIDIOC_S_CTRL " + control.name, node);
    }
    if (!r)
        return tl::unexpected(r.error().message);
    return {};
}

std::vector<ControlResult> applyControls(Sys& sys, int fd, std::string_view node,
                                         const std::vector<ControlRequest>& requests) {
    std::vector<ControlResult> results;
    if (requests.empty())
        return results;
    auto controls = listControls(sys, fd, node);
    for (const ControlRequest& request : requests) {
        ControlResult result;
        result.name = request.name;
        if (request.name.empty()) {
            char id[32];
            std::snprintf(id, sizeof id, "control 0x%08x", request.id);
            result.name = id;
        }
        if (!controls) {
            result.error = controls.error();
        } else if (const ControlInfo* c = findControl(*controls, request); !c) {
            result.error = std::string(node) + ": no control '" + result.name + "'";
        } else {
            result.name = c->name;
            auto value = controlValue(*c, request.value);
            if (!value)
                result.error = std::string(node) + ": " + value.error();
            else if (auto set = setControl(sys, fd, node, *c, *value); !set)
                result.error = set.error();
            else
                result.value = *value;
        }
        results.push_back(std::move(result));
    }
    return results;
}

} // namespace rangefinder::drivers
