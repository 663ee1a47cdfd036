// SPDX-License-Identifier: Apache-2.0
// The settings schema: every config key bound to its field, with type, range and meaning.
#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/config/config.h"

namespace rangefinder::config {

// One value a key may take, as written in TOML, for an enumeration.
template <typename T> using Choices = std::vector<std::pair<std::string, T>>;

// Visits every setting. `section` starts a TOML table with its description.
class Binder {
public:
    virtual ~Binder() = default;
    virtual void section(const std::string& name, const std::string& doc) = 0;
    virtual void integer(const std::string& key, int& field, long lo, long hi,
                         const std::string& doc) = 0;
    virtual void number(const std::string& key, double& field, double lo, double hi,
                        const std::string& doc) = 0;
    virtual void boolean(const std::string& key, bool& field, const std::string& doc) = 0;
    virtual void text(const std::string& key, std::string& field, const std::string& doc) = 0;
    virtual void numbers(const std::string& key, std::vector<double*> fields,
                         const std::string& doc) = 0;
    virtual void integers(const std::string& key, std::array<int, 8>& fields, long lo, long hi,
                          const std::string& doc) = 0;
    // An enumeration: the field is set from the word's index into `words`.
    virtual void choice(const std::string& key, int& index, const std::vector<std::string>& words,
                        const std::string& doc) = 0;

    // Typed helpers over the primitives above.
    template <typename Rep, typename Period>
    void duration(const std::string& key, std::chrono::duration<Rep, Period>& field, long lo,
                  long hi, const std::string& doc) {
        int value = static_cast<int>(field.count());
        integer(key, value, lo, hi, doc);
        field = std::chrono::duration<Rep, Period>(value);
    }
    void size(const std::string& key, std::size_t& field, long lo, long hi,
              const std::string& doc) {
        int value = static_cast<int>(field);
        integer(key, value, lo, hi, doc);
        field = static_cast<std::size_t>(value);
    }
    template <typename T>
    void enumeration(const std::string& key, T& field, const Choices<T>& choices,
                     const std::string& doc) {
        std::vector<std::string> words;
        int index = 0;
        for (std::size_t i = 0; i < choices.size(); ++i) {
            words.push_back(choices[i].first);
            if (choices[i].second == field)
                index = static_cast<int>(i);
        }
        choice(key, index, words, doc);
        field = choices[static_cast<std::size_t>(index)].second;
    }
};

// Binds every key of `config` (the one place the schema is written).
void describe(Config& config, Binder& binder);

} // namespace rangefinder::config
