#pragma once
// Command-line arguments shared by every application: `-case DIR`, `-help`, plus options
// an application declares. Errors are spherule::Error naming the option.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spherule {

class Arguments {
public:
    struct Option {
        std::string name;      // without the dash: "case"
        std::string argument;  // "" for a flag, else the placeholder shown in -help ("DIR")
        std::string help;
    };

    Arguments(std::string application, std::string synopsis);
    void addOption(const std::string& name, const std::string& argument, const std::string& help);
    void addPositional(const std::string& name, const std::string& help);

    // Parses argv; returns false if -help was given (usage printed to stdout).
    bool parse(int argc, char** argv);

    bool found(const std::string& option) const { return values_.count(option) > 0; }
    std::optional<std::string> value(const std::string& option) const;
    const std::vector<std::string>& positionals() const { return positionals_; }
    std::filesystem::path caseDir() const;  // -case DIR, or the current directory
    std::string usage() const;
    const std::string& application() const { return application_; }

private:
    std::string application_;
    std::string synopsis_;
    std::vector<Option> options_;
    std::vector<std::pair<std::string, std::string>> positionalHelp_;
    std::map<std::string, std::string> values_;
    std::vector<std::string> positionals_;
};

// The banner every application prints (to stderr): name, version, case.
void printBanner(const std::string& application, const std::filesystem::path& caseDir);

}  // namespace spherule
