#include "io/Arguments.hpp"

#include <iostream>
#include <sstream>

#include "core/Error.hpp"

namespace spherule {

Arguments::Arguments(std::string application, std::string synopsis)
    : application_(std::move(application)), synopsis_(std::move(synopsis))
{
    addOption("case", "DIR", "case directory (default: the current directory)");
    addOption("help", "", "print this usage and exit");
}

void Arguments::addOption(const std::string& name, const std::string& argument, const std::string& help)
{
    options_.push_back({name, argument, help});
}

void Arguments::addPositional(const std::string& name, const std::string& help)
{
    positionalHelp_.emplace_back(name, help);
}

bool Arguments::parse(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        std::string word = argv[i];
        if (word.size() > 1 && word[0] == '-' && !(word[1] >= '0' && word[1] <= '9') && word[1] != '.') {
            std::string name = word.substr(word[1] == '-' ? 2 : 1);
            if (name == "h") name = "help";
            const Option* option = nullptr;
            for (const auto& o : options_)
                if (o.name == name) option = &o;
            if (!option)
                throw Error(SourceLocation{}, application_,
                            "unknown option '" + word + "' (see " + application_ + " -help)");
            if (option->argument.empty()) {
                values_[name] = "";
            } else {
                if (i + 1 >= argc)
                    throw Error(SourceLocation{}, application_,
                                "option '-" + name + "' needs an argument " + option->argument);
                values_[name] = argv[++i];
            }
        } else {
            positionals_.push_back(word);
        }
    }
    if (found("help")) {
        std::cout << usage();
        return false;
    }
    if (positionals_.size() > positionalHelp_.size())
        throw Error(SourceLocation{}, application_,
                    "unexpected argument '" + positionals_[positionalHelp_.size()] + "' (see " + application_ +
                        " -help)");
    if (positionals_.size() < positionalHelp_.size())
        throw Error(SourceLocation{}, application_,
                    "missing argument " + positionalHelp_[positionals_.size()].first + " (see " + application_ +
                        " -help)");
    const auto dir = caseDir();
    if (!std::filesystem::is_directory(dir))
        throw Error(SourceLocation{}, application_, "case directory '" + dir.string() + "' does not exist");
    return true;
}

std::optional<std::string> Arguments::value(const std::string& option) const
{
    auto it = values_.find(option);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::filesystem::path Arguments::caseDir() const
{
    auto dir = value("case");
    return dir ? std::filesystem::path(*dir) : std::filesystem::current_path();
}

std::string Arguments::usage() const
{
    std::ostringstream s;
    s << "Usage: " << application_ << " [OPTIONS]";
    for (const auto& [name, help] : positionalHelp_) s << ' ' << name;
    s << "\n\n" << synopsis_ << "\n\n";
    for (const auto& [name, help] : positionalHelp_) s << "  " << name << "\n      " << help << '\n';
    s << "Options:\n";
    for (const auto& o : options_) {
        std::string head = "-" + o.name + (o.argument.empty() ? "" : " " + o.argument);
        s << "  " << head << std::string(head.size() < 22 ? 22 - head.size() : 1, ' ') << o.help << '\n';
    }
    return s.str();
}

void printBanner(const std::string& application, const std::filesystem::path& caseDir)
{
    std::cerr << application << " (Spherule " << SPHERULE_VERSION << ")  case: "
              << std::filesystem::absolute(caseDir).lexically_normal().string() << '\n';
}

}  // namespace spherule
