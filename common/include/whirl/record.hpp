// Record: one YAML map of a model file, validated against its schema (schema.hpp): values in SI, absent optional
// keys as their default, unknown keys rejected, and every error an InputError located FILE:LINE: key. Paths given
// in a model file are relative to that file (resolvePath, Record::filePath), resolved here once for every reader.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "whirl/schema.hpp"

namespace whirl::schema {

// One validated YAML map. Values are returned in SI; absent optional keys give their default.
class Record {
public:
    // Parse a file / a text and validate it against `schema`. Throws whirl::InputError.
    static Record parseFile(const std::string& path, const Schema& schema);
    static Record parseText(const std::string& text, const std::string& filename, const Schema& schema);

    bool has(const std::string& key) const;  // present in the file
    double real(const std::string& key) const;
    int integer(const std::string& key) const;
    bool boolean(const std::string& key) const;
    std::string text(const std::string& key) const;  // String and Choice
    // A file named by the String key `key`: its text, relative to this record's file unless absolute (resolvePath).
    std::string filePath(const std::string& key) const;
    std::vector<double> reals(const std::string& key) const;
    std::vector<std::vector<double>> matrix(const std::string& key) const;
    Record object(const std::string& key) const;  // an absent optional object gives an empty record
    std::vector<Record> objects(const std::string& key) const;

    int line(const std::string& key = {}) const;  // 1-based line of the key's value (or of this map)
    int lineOfItem(const std::string& key, std::size_t i) const;  // line of element/row i of a list or matrix
    // Throw an InputError located at element/row i of list/matrix `key` (path "key[i]").
    [[noreturn]] void failItem(const std::string& key, std::size_t i, const std::string& rule, const std::string& got = {}) const;
    std::string path(const std::string& key) const;  // e.g. "blade.stations[3].EI_flap"
    const std::string& file() const { return doc_->file; }
    const std::string& sourceText() const { return doc_->text; }
    const Schema& schema() const { return *schema_; }

    // Throw an InputError located at `key` of this record.
    [[noreturn]] void fail(const std::string& key, const std::string& rule, const std::string& got = {}) const;

private:
    struct Doc {
        std::string file, text;
    };
    Record(std::shared_ptr<const Doc> doc, const Schema* schema, YAML::Node node, std::string path, int line);
    const Key& keyOf(const std::string& key) const;
    YAML::Node valueOf(const std::string& key) const;  // null node when absent
    void validate() const;

    std::shared_ptr<const Doc> doc_;
    const Schema* schema_ = nullptr;
    YAML::Node node_;
    std::string path_;
    int line_ = 0;
};

// A file named in the model file `including_file`: `path` itself when absolute, else relative to the folder of
// `including_file` (lexically normal).
std::string resolvePath(const std::string& including_file, const std::string& path);

}  // namespace whirl::schema
