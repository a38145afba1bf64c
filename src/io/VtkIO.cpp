#include "io/VtkIO.hpp"

#include <cerrno>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <type_traits>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataCompressor.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include "core/Error.hpp"
#include "io/WriteFailure.hpp"

namespace spherule {

namespace fs = std::filesystem;

namespace {

Error fileError(const fs::path& file, const std::string& message, const std::string& entry = "")
{
    return Error(SourceLocation{file.string(), 0, 0}, entry, message);
}

// VTK reports problems through vtkErrorMacro/vtkWarningMacro, which print to its global
// output window unless the reporting object has an observer. This observer collects them,
// so a failure becomes one spherule::Error and nothing is printed.
class VtkMessages : public vtkCommand {
public:
    static VtkMessages* New() { return new VtkMessages; }

    void Execute(vtkObject*, unsigned long event, void* callData) override
    {
        if (event != vtkCommand::ErrorEvent) return;  // warnings are dropped: errors decide
        errors_.push_back(clean(callData ? static_cast<const char*>(callData) : ""));
    }

    void observe(vtkObject* object)
    {
        if (!object) return;
        object->AddObserver(vtkCommand::ErrorEvent, this);
        object->AddObserver(vtkCommand::WarningEvent, this);
    }

    bool any() const { return !errors_.empty(); }
    std::string first() const { return errors_.empty() ? std::string("unknown VTK error") : errors_.front(); }
    std::string firstOrEmpty() const { return errors_.empty() ? std::string() : errors_.front(); }

private:
    // "ERROR: In file.cxx, line N\nvtkClass (0x...): text\n\n" -> "text"
    static std::string clean(std::string text)
    {
        if (const auto newline = text.find('\n'); text.rfind("ERROR:", 0) == 0 && newline != std::string::npos)
            text.erase(0, newline + 1);
        if (const auto colon = text.find("): "); colon != std::string::npos && text.find(" (0x") < colon)
            text.erase(0, colon + 3);
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
        return text;
    }

    std::vector<std::string> errors_;
};

// vtkXMLReader creates its parser, and the parser its decompressor, while reading; these
// subclasses attach the observer to each as it is created, so none of them prints.
class ObservedParser : public vtkXMLDataParser {
public:
    static ObservedParser* New();
    vtkTypeMacro(ObservedParser, vtkXMLDataParser)

    void SetCompressor(vtkDataCompressor* compressor) override
    {
        vtkXMLDataParser::SetCompressor(compressor);
        if (messages) messages->observe(compressor);
    }

    VtkMessages* messages = nullptr;
};
vtkStandardNewMacro(ObservedParser);

class ObservedReader : public vtkXMLUnstructuredGridReader {
public:
    static ObservedReader* New();
    vtkTypeMacro(ObservedReader, vtkXMLUnstructuredGridReader)

    VtkMessages* messages = nullptr;

protected:
    void CreateXMLParser() override
    {
        if (this->XMLParser) this->DestroyXMLParser();
        ObservedParser* parser = ObservedParser::New();
        parser->messages = messages;
        if (messages) messages->observe(parser);
        this->XMLParser = parser;
    }
};
vtkStandardNewMacro(ObservedReader);

std::string temporaryName(const fs::path& path)
{
    // Hidden, and unique per process and call, so concurrent writers never share it.
    std::random_device entropy;
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp.";
    name += std::to_string(::getpid());
    name += '.';
    name += std::to_string(entropy() % 1000000u);
    return name;
}

// Whether `name` is one of temporaryName's: "." <file> ".tmp." <pid> "." <n>.
bool isTemporaryName(const std::string& name)
{
    const std::size_t tmp = name.rfind(".tmp.");
    if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos || tmp < 2) return false;
    const std::string suffix = name.substr(tmp + 5);  // <pid>.<n>
    const std::size_t dot = suffix.find('.');
    auto digits = [](const std::string& text) {
        return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    };
    return dot != std::string::npos && digits(suffix.substr(0, dot)) && digits(suffix.substr(dot + 1));
}

void checkTable(const PointTable& table, const fs::path& file)
{
    if (table.points.size() % 3 != 0)
        throw fileError(file, "point table has " + std::to_string(table.points.size()) +
                                  " coordinates, not a multiple of 3");
    const std::size_t n = table.size();
    std::set<std::string> names;
    for (const PointArray& array : table.arrays) {
        if (array.name.empty()) throw fileError(file, "point array without a name");
        if (!names.insert(array.name).second) throw fileError(file, "point array '" + array.name + "' appears twice");
        if (array.components < 1) throw fileError(file, "point array '" + array.name + "' has no components");
        const std::size_t expected = n * static_cast<std::size_t>(array.components);
        const std::size_t actual = array.integer ? array.ints.size() : array.real.size();
        if (actual != expected)
            throw fileError(file, "point array '" + array.name + "' has " + std::to_string(actual) +
                                      " values, expected " + std::to_string(expected) + " (" +
                                      std::to_string(n) + " points x " + std::to_string(array.components) +
                                      " components)");
    }
}

vtkSmartPointer<vtkUnstructuredGrid> toGrid(const PointTable& table)
{
    const auto n = static_cast<vtkIdType>(table.size());
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();

    vtkNew<vtkDoubleArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(n);
    std::copy(table.points.begin(), table.points.end(), coordinates->GetPointer(0));
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    grid->SetPoints(points);

    // One VTK_VERTEX cell per point: ParaView then renders the particles without a filter.
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(n + 1);
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    grid->SetCells(VTK_VERTEX, cells);

    for (const PointArray& array : table.arrays) {
        vtkSmartPointer<vtkDataArray> data;
        if (array.integer) {
            auto ints = vtkSmartPointer<vtkTypeInt64Array>::New();
            ints->SetNumberOfComponents(array.components);
            ints->SetNumberOfTuples(n);
            std::copy(array.ints.begin(), array.ints.end(), ints->GetPointer(0));
            data = ints;
        } else {
            auto reals = vtkSmartPointer<vtkDoubleArray>::New();
            reals->SetNumberOfComponents(array.components);
            reals->SetNumberOfTuples(n);
            std::copy(array.real.begin(), array.real.end(), reals->GetPointer(0));
            data = reals;
        }
        data->SetName(array.name.c_str());
        grid->GetPointData()->AddArray(data);
    }

    for (const auto& [name, value] : table.fieldData) {
        vtkNew<vtkDoubleArray> field;
        field->SetName(name.c_str());
        field->SetNumberOfComponents(1);
        field->SetNumberOfTuples(1);
        field->SetValue(0, value);
        grid->GetFieldData()->AddArray(field);
    }
    return grid;
}

// Copies any numeric VTK array: floating types into `real`, integer types into `ints`.
void copyArray(vtkDataArray* data, PointArray& array, const fs::path& file)
{
    const auto count = static_cast<std::size_t>(data->GetNumberOfValues());
    const int type = data->GetDataType();
    array.integer = !(type == VTK_DOUBLE || type == VTK_FLOAT);
    if (array.integer)
        array.ints.resize(count);
    else
        array.real.resize(count);
    bool overflow = false;
    switch (type) {
        vtkTemplateMacro({
            const auto* source = static_cast<const VTK_TT*>(data->GetVoidPointer(0));
            if constexpr (std::is_floating_point_v<VTK_TT>) {
                for (std::size_t i = 0; i < count; ++i) array.real[i] = static_cast<double>(source[i]);
            } else {
                for (std::size_t i = 0; i < count; ++i) {
                    if constexpr (std::is_unsigned_v<VTK_TT> && sizeof(VTK_TT) >= sizeof(std::int64_t))
                        overflow = overflow ||
                                   source[i] > static_cast<VTK_TT>(std::numeric_limits<std::int64_t>::max());
                    array.ints[i] = static_cast<std::int64_t>(source[i]);
                }
            }
        });
        default:
            throw fileError(file, "point array '" + array.name + "' has unsupported type " +
                                      data->GetDataTypeAsString());
    }
    if (overflow) throw fileError(file, "point array '" + array.name + "' has values beyond Int64");
}

PointTable fromGrid(vtkUnstructuredGrid* grid, const fs::path& file)
{
    PointTable table;
    const vtkIdType n = grid->GetNumberOfPoints();
    if (n > 0) {
        vtkDataArray* coordinates = grid->GetPoints()->GetData();
        if (coordinates->GetNumberOfComponents() != 3) throw fileError(file, "points do not have 3 components");
        PointArray scratch;
        scratch.name = "Points";
        copyArray(coordinates, scratch, file);
        if (scratch.integer) throw fileError(file, "points are not floating point");
        table.points = std::move(scratch.real);
    }

    vtkPointData* pointData = grid->GetPointData();
    for (int a = 0; a < pointData->GetNumberOfArrays(); ++a) {
        vtkAbstractArray* abstract = pointData->GetAbstractArray(a);
        const std::string name = abstract->GetName() ? abstract->GetName() : "";
        auto* data = vtkDataArray::SafeDownCast(abstract);
        if (!data) throw fileError(file, "point array '" + name + "' is not numeric");
        if (data->GetNumberOfTuples() != n)
            throw fileError(file, "point array '" + name + "' has " + std::to_string(data->GetNumberOfTuples()) +
                                      " tuples for " + std::to_string(n) + " points");
        PointArray array;
        array.name = name;
        array.components = data->GetNumberOfComponents();
        copyArray(data, array, file);
        table.arrays.push_back(std::move(array));
    }

    vtkFieldData* fieldData = grid->GetFieldData();
    for (int a = 0; a < fieldData->GetNumberOfArrays(); ++a) {
        vtkDataArray* data = fieldData->GetArray(a);  // null for string arrays
        if (!data || !data->GetName() || data->GetNumberOfValues() != 1) continue;
        table.fieldData.emplace_back(data->GetName(), data->GetComponent(0, 0));
    }
    return table;
}

std::string formatTime(double time)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, time);  // shortest round trip
    return std::string(buffer, result.ptr);
}

std::string escapeXml(const std::string& text)
{
    std::string escaped;
    for (const char c : text) {
        switch (c) {
            case '&': escaped += "&amp;"; break;
            case '<': escaped += "&lt;"; break;
            case '>': escaped += "&gt;"; break;
            case '"': escaped += "&quot;"; break;
            case '\'': escaped += "&apos;"; break;
            default: escaped += c;
        }
    }
    return escaped;
}

std::optional<long long> parseInteger(const char* text)
{
    if (!text) return std::nullopt;
    long long value = 0;
    const char* end = text + std::strlen(text);
    const auto parsed = std::from_chars(text, end, value);
    if (parsed.ec != std::errc() || parsed.ptr != end) return std::nullopt;
    return value;
}

// VTK 9.1's reader trusts the XML header: a DataArray without a valid `type` crashes it,
// an absurd NumberOfPoints makes it allocate without bound. The header is checked first.
void checkDataArrays(vtkXMLDataElement* element, const fs::path& file)
{
    static constexpr std::array<std::string_view, 12> types = {
        "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64", "Float32", "Float64", "String",
        "Bit"};
    for (int i = 0; i < element->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* child = element->GetNestedElement(i);
        if (std::strcmp(child->GetName(), "DataArray") == 0) {
            const char* name = child->GetAttribute("Name");
            const std::string what = std::string("corrupt header: DataArray '") + (name ? name : "") + "'";
            const char* type = child->GetAttribute("type");
            if (!type || std::find(types.begin(), types.end(), std::string_view(type)) == types.end())
                throw fileError(file, what + " has no valid type");
            const char* format = child->GetAttribute("format");
            const std::string_view f = format ? format : "";
            if (f != "ascii" && f != "binary" && f != "appended") throw fileError(file, what + " has no valid format");
            if (f == "appended" && parseInteger(child->GetAttribute("offset")).value_or(-1) < 0)
                throw fileError(file, what + " has no valid offset");
            if (const char* components = child->GetAttribute("NumberOfComponents")) {
                const long long c = parseInteger(components).value_or(0);
                if (c < 1 || c > 1000) throw fileError(file, what + " has an invalid NumberOfComponents");
            }
            if (const char* tuples = child->GetAttribute("NumberOfTuples"))
                if (parseInteger(tuples).value_or(-1) < 0)
                    throw fileError(file, what + " has an invalid NumberOfTuples");
        }
        checkDataArrays(child, file);
    }
}

// The bytes of base64 `text`, up to its first padding or character outside the alphabet;
// nullopt if that leaves a lone character (no whole byte).
std::optional<std::string> decodeBase64(std::string_view text)
{
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::string bytes;
    for (std::size_t at = 0; at + 4 <= text.size(); at += 4) {
        int group[4];
        int valid = 0;
        while (valid < 4 && (group[valid] = value(text[at + static_cast<std::size_t>(valid)])) >= 0) ++valid;
        if (valid == 0) return bytes;
        if (valid == 1) return std::nullopt;
        const unsigned bits = (static_cast<unsigned>(group[0]) << 18) | (static_cast<unsigned>(group[1]) << 12) |
                              (valid > 2 ? static_cast<unsigned>(group[2]) << 6 : 0u) |
                              (valid > 3 ? static_cast<unsigned>(group[3]) : 0u);
        bytes += static_cast<char>(bits >> 16);
        if (valid > 2) bytes += static_cast<char>((bits >> 8) & 0xff);
        if (valid > 3) bytes += static_cast<char>(bits & 0xff);
        if (valid < 4) break;
    }
    return bytes;
}

// VTK 9.1 also trusts the block headers of appended data (a zero block size crashes it
// with a division by zero): each appended array's header must fit the file. Raw and base64
// appended data alike: VTK encodes a compressed array's header as its own base64 run.
void checkAppendedBlocks(vtkXMLDataElement* root, const fs::path& file, long long bytes)
{
    vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
    const char* encoding = appended ? appended->GetAttribute("encoding") : nullptr;
    if (!encoding) return;
    const bool base64 = std::strcmp(encoding, "base64") == 0;
    if (!base64 && std::strcmp(encoding, "raw") != 0) throw fileError(file, "corrupt header: invalid encoding");

    const char* headerType = root->GetAttribute("header_type");
    const std::string_view header = headerType ? headerType : "UInt32";
    if (header != "UInt32" && header != "UInt64") throw fileError(file, "corrupt header: invalid header_type");
    const int wordBytes = header == "UInt64" ? 8 : 4;
    const char* byteOrder = root->GetAttribute("byte_order");
    const bool bigEndian = byteOrder && std::strcmp(byteOrder, "BigEndian") == 0;
    const bool compressed = root->GetAttribute("compressor") != nullptr;

    // The data start after the '_' that follows <AppendedData ...>.
    std::ifstream in(file, std::ios::binary);
    std::string head(static_cast<std::size_t>(std::min<long long>(bytes, 1 << 20)), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    const std::size_t tag = head.find("<AppendedData");
    const std::size_t close = tag == std::string::npos ? tag : head.find('>', tag);
    const std::size_t underscore = close == std::string::npos ? close : head.find('_', close);
    if (underscore == std::string::npos) throw fileError(file, "corrupt file: no start of appended data");
    const long long base = static_cast<long long>(underscore) + 1;

    // The file bytes holding `count` header words at `at`: raw bytes, or their base64 run.
    auto stored = [&](long long count) { return base64 ? (count * wordBytes + 2) / 3 * 4 : count * wordBytes; };
    // The first `count` header words of the array stored at `at`.
    auto readWords = [&](long long at, long long count) -> std::optional<std::vector<unsigned long long>> {
        const long long length = stored(count);
        if (at < 0 || length > bytes - at) return std::nullopt;
        std::string text(static_cast<std::size_t>(length), '\0');
        in.clear();
        in.seekg(at);
        if (!in.read(text.data(), length)) return std::nullopt;
        if (base64) {
            auto decoded = decodeBase64(text);
            if (!decoded || decoded->size() < static_cast<std::size_t>(count * wordBytes)) return std::nullopt;
            text = std::move(*decoded);
        }
        std::vector<unsigned long long> words(static_cast<std::size_t>(count));
        for (long long w = 0; w < count; ++w)
            for (int b = 0; b < wordBytes; ++b) {
                const auto byte = static_cast<unsigned char>(text[static_cast<std::size_t>(w * wordBytes + b)]);
                words[static_cast<std::size_t>(w)] |= static_cast<unsigned long long>(byte)
                                                      << (8 * (bigEndian ? wordBytes - 1 - b : b));
            }
        return words;
    };
    // The data bytes the file can still hold from `at` on.
    const auto fileBytes = static_cast<unsigned long long>(bytes);
    auto capacity = [&](long long at) {
        const auto left = at < bytes ? static_cast<unsigned long long>(bytes - at) : 0ULL;
        return base64 ? left / 4 * 3 : left;
    };
    std::function<void(vtkXMLDataElement*)> check = [&](vtkXMLDataElement* element) {
        for (int i = 0; i < element->GetNumberOfNestedElements(); ++i) {
            vtkXMLDataElement* array = element->GetNestedElement(i);
            const char* format = array->GetAttribute("format");
            if (std::strcmp(array->GetName(), "DataArray") == 0 && format && std::strcmp(format, "appended") == 0) {
                const char* name = array->GetAttribute("Name");
                const std::string bad = std::string("corrupt data of array '") + (name ? name : "") + "'";
                const long long at = base + parseInteger(array->GetAttribute("offset")).value_or(0);
                if (!compressed) {
                    const auto size = readWords(at, 1);
                    if (!size || (*size)[0] > capacity(at + stored(1))) throw fileError(file, bad);
                    continue;
                }
                const auto first = readWords(at, 3);  // blocks, block size, last block size
                if (!first) throw fileError(file, bad);
                const unsigned long long blocks = (*first)[0], blockSize = (*first)[1], lastSize = (*first)[2];
                if (blocks > fileBytes / static_cast<unsigned>(wordBytes)) throw fileError(file, bad);
                if (blocks > 0 && (blockSize == 0 || blockSize > (1ULL << 31) || lastSize > blockSize))
                    throw fileError(file, bad);
                const auto words = readWords(at, 3 + static_cast<long long>(blocks));
                if (!words) throw fileError(file, bad);
                unsigned long long total = 0;
                for (std::size_t b = 3; b < words->size(); ++b) {
                    if ((*words)[b] > fileBytes) throw fileError(file, bad);
                    total += (*words)[b];
                }
                if (total > capacity(at + stored(3 + static_cast<long long>(blocks)))) throw fileError(file, bad);
            }
            check(array);
        }
    };
    check(root);
}

// VTK 9.1 reads NumberOfPoints tuples of each array and ignores what follows, so a file whose
// NumberOfPoints was edited would run with part of its particles: every point array must hold
// exactly NumberOfPoints x NumberOfComponents values, not one more or fewer. VTK's own parser
// reads the word just past that count and the last one within it, whatever the encoding.
// `parser` has parsed `file` from a stream still open (checkHeader's).
void checkArrayLengths(const fs::path& file, vtkXMLDataParser* parser, VtkMessages* messages)
{
    vtkXMLDataElement* root = parser->GetRootElement();
    if (const char* compressor = root->GetAttribute("compressor")) {
        if (std::strcmp(compressor, "vtkZLibDataCompressor") != 0) return;  // VTK's reader judges others
        vtkNew<vtkZLibDataCompressor> zlib;
        messages->observe(zlib);
        parser->SetCompressor(zlib);
    }
    vtkXMLDataElement* grid = root->FindNestedElementWithName("UnstructuredGrid");
    for (int p = 0; p < grid->GetNumberOfNestedElements(); ++p) {
        vtkXMLDataElement* piece = grid->GetNestedElement(p);
        if (std::strcmp(piece->GetName(), "Piece") != 0) continue;
        const auto points = static_cast<vtkTypeUInt64>(parseInteger(piece->GetAttribute("NumberOfPoints")).value_or(0));
        for (const char* section : {"Points", "PointData"}) {
            vtkXMLDataElement* arrays = piece->FindNestedElementWithName(section);
            for (int a = 0; arrays && a < arrays->GetNumberOfNestedElements(); ++a) {
                vtkXMLDataElement* array = arrays->GetNestedElement(a);
                int wordType = 0;
                const char* format = array->GetAttribute("format");
                if (std::strcmp(array->GetName(), "DataArray") != 0 || !array->GetWordTypeAttribute("type", wordType) ||
                    !format || wordType == VTK_STRING || wordType == VTK_BIT)
                    continue;
                const auto components =
                    static_cast<vtkTypeUInt64>(parseInteger(array->GetAttribute("NumberOfComponents")).value_or(1));
                const vtkTypeUInt64 expected = points * components;
                std::array<unsigned char, 8> word{};
                auto wordsAt = [&](vtkTypeUInt64 index) -> std::size_t {
                    if (std::strcmp(format, "appended") == 0)
                        return parser->ReadAppendedData(parseInteger(array->GetAttribute("offset")).value_or(0),
                                                        word.data(), index, 1, wordType);
                    return parser->ReadInlineData(array, std::strcmp(format, "ascii") == 0, word.data(), index, 1,
                                                  wordType);
                };
                const bool more = wordsAt(expected) > 0;
                if (!more && (expected == 0 || wordsAt(expected - 1) > 0)) continue;
                const char* name = array->GetAttribute("Name");
                const std::string what = std::string(section) == "Points"
                                             ? std::string("the points hold")
                                             : std::string("point array '") + (name ? name : "") + "' holds";
                throw fileError(file,
                                what + (more ? " more" : " fewer") + " values than NumberOfPoints " +
                                    std::to_string(points) + " x " + std::to_string(components) +
                                    " (NumberOfPoints edited, or the file cut short?)",
                                "NumberOfPoints");
            }
        }
    }
}

void checkHeader(const fs::path& file)
{
    // A stream, not a file name: the parser then keeps it open for checkArrayLengths' reads.
    std::ifstream stream(file, std::ios::binary);
    if (!stream) throw fileError(file, "cannot read VTK file: cannot open it");
    vtkNew<VtkMessages> messages;
    vtkNew<vtkXMLDataParser> parser;
    messages->observe(parser);
    parser->SetStream(&stream);
    if (!parser->Parse() || messages->any()) throw fileError(file, "cannot read VTK file: " + messages->first());
    vtkXMLDataElement* root = parser->GetRootElement();
    const char* type = root ? root->GetAttribute("type") : nullptr;
    if (!root || std::strcmp(root->GetName(), "VTKFile") != 0 || !type || std::strcmp(type, "UnstructuredGrid") != 0)
        throw fileError(file, "not a VTK unstructured grid (.vtu) file");
    vtkXMLDataElement* grid = root->FindNestedElementWithName("UnstructuredGrid");
    if (!grid) throw fileError(file, "corrupt header: no <UnstructuredGrid> element");

    // zlib expands at most ~1032:1, so a point (24 bytes of coordinates) costs at least
    // 1/43 byte of file whatever the encoding: a larger count is a corrupt header.
    std::error_code ec;
    const auto bytes = static_cast<long long>(fs::file_size(file, ec));
    const long long maxCount = 64 * (bytes + 1024);
    for (int i = 0; i < grid->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* piece = grid->GetNestedElement(i);
        if (std::strcmp(piece->GetName(), "Piece") != 0) continue;
        for (const char* count : {"NumberOfPoints", "NumberOfCells"}) {
            const long long n = parseInteger(piece->GetAttribute(count)).value_or(-1);
            if (n < 0 || n > maxCount)
                throw fileError(file, std::string("corrupt header: invalid ") + count + " for a file of " +
                                          std::to_string(bytes) + " bytes");
        }
    }
    checkDataArrays(root, file);
    if (vtkXMLDataElement* points = grid->LookupElementWithName("Points"))
        for (int i = 0; i < points->GetNumberOfNestedElements(); ++i)
            if (parseInteger(points->GetNestedElement(i)->GetAttribute("NumberOfComponents")).value_or(1) != 3)
                throw fileError(file, "corrupt header: points do not have 3 components");
    checkAppendedBlocks(root, file, bytes);
    checkArrayLengths(file, parser, messages);
}

}  // namespace

void writeAtomically(const fs::path& path, const std::function<void(const fs::path& tmp)>& writer)
{
    const fs::path parent = path.parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw fileError(path, "cannot create directory '" + parent.string() + "': " + ec.message());
    }
    const fs::path tmp = parent / temporaryName(path);
    try {
        writer(tmp);
    } catch (...) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw;
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw fileError(path, "cannot write file: " + ec.message());
    }
}

std::vector<fs::path> removeStaleTemporaries(const fs::path& dir)
{
    std::vector<fs::path> found;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (it.depth() >= 2) it.disable_recursion_pending();
        std::error_code entry;
        if (it->is_regular_file(entry) && isTemporaryName(it->path().filename().string())) found.push_back(it->path());
    }
    std::vector<fs::path> removed;
    for (const fs::path& file : found)
        if (std::error_code entry; fs::remove(file, entry)) removed.push_back(file.lexically_relative(dir));
    std::sort(removed.begin(), removed.end());
    return removed;
}

void writeVtu(const PointTable& table, const fs::path& file, VtuEncoding encoding)
{
    checkTable(table, file);
    const vtkSmartPointer<vtkUnstructuredGrid> grid = toGrid(table);
    writeAtomically(file, [&](const fs::path& tmp) {
        vtkNew<VtkMessages> messages;
        vtkNew<vtkXMLUnstructuredGridWriter> writer;
        messages->observe(writer);
        writer->SetInputData(grid);
        writer->SetFileName(tmp.c_str());
        if (encoding == VtuEncoding::ascii) {
            writer->SetDataModeToAscii();
        } else {
            if (encoding == VtuEncoding::inlineBase64) {
                writer->SetDataModeToBinary();
            } else {
                writer->SetDataModeToAppended();
                writer->SetEncodeAppendedData(encoding == VtuEncoding::appendedBase64 ? 1 : 0);
            }
            writer->SetCompressorTypeToZLib();
            // Level 1: a third less CPU than VTK's default 5 for files 1% larger (measured on
            // 1e6 particles with 8 scalar fields).
            writer->SetCompressionLevel(1);
            writer->SetHeaderTypeToUInt64();  // blocks beyond 4 GiB
            messages->observe(writer->GetCompressor());
        }
        errno = 0;
        const int ok = writer->Write();
        if (!ok || messages->any() || writer->GetErrorCode() != 0)
            throw fileError(file, "cannot write VTK file: " +
                                      vtkWriteFailure(writer->GetErrorCode(), messages->firstOrEmpty(), errno));
    });
}

void writeVtu(const PointTable& table, const fs::path& file, bool binary)
{
    writeVtu(table, file, binary ? VtuEncoding::appendedBase64 : VtuEncoding::ascii);
}

PointTable readVtu(const fs::path& file)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw fileError(file, "cannot read VTK file: no such file");

    checkHeader(file);

    vtkNew<VtkMessages> messages;
    vtkNew<ObservedReader> reader;
    reader->messages = messages;
    messages->observe(reader);
    messages->observe(reader->GetExecutive());
    reader->SetFileName(file.c_str());
    try {
        reader->Update();
    } catch (const std::bad_alloc&) {  // a corrupt size in the header
        throw fileError(file, "cannot read VTK file: out of memory allocating its arrays (corrupt sizes?)");
    } catch (const std::exception& e) {
        throw fileError(file, std::string("cannot read VTK file: ") + e.what());
    }
    vtkUnstructuredGrid* grid = reader->GetOutput();
    if (messages->any() || reader->GetErrorCode() != 0 || !grid)
        throw fileError(file, "cannot read VTK file: " + messages->first());
    if (grid->GetNumberOfPoints() > 0 && !grid->GetPoints())
        throw fileError(file, "cannot read VTK file: no points");
    return fromGrid(grid, file);
}

PvdSeries::PvdSeries(fs::path file) : file_(std::move(file)) {}

void PvdSeries::load(double upTo)
{
    entries_.clear();
    std::error_code ec;
    if (!fs::exists(file_, ec)) return;

    vtkNew<VtkMessages> messages;
    vtkNew<vtkXMLDataParser> parser;
    messages->observe(parser);
    parser->SetFileName(file_.c_str());
    if (!parser->Parse() || messages->any())
        throw fileError(file_, "malformed ParaView collection: " + messages->first());
    vtkXMLDataElement* root = parser->GetRootElement();
    const char* type = root ? root->GetAttribute("type") : nullptr;
    if (!root || std::strcmp(root->GetName(), "VTKFile") != 0 || !type || std::strcmp(type, "Collection") != 0)
        throw fileError(file_, "malformed ParaView collection: root is not <VTKFile type=\"Collection\">");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection) throw fileError(file_, "malformed ParaView collection: no <Collection> element");

    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* dataSet = collection->GetNestedElement(i);
        if (std::strcmp(dataSet->GetName(), "DataSet") != 0) continue;
        const char* timestep = dataSet->GetAttribute("timestep");
        const char* relative = dataSet->GetAttribute("file");
        if (!timestep || !relative)
            throw fileError(file_, "malformed ParaView collection: <DataSet> " + std::to_string(i + 1) +
                                       " lacks 'timestep' or 'file'");
        double time = 0;
        const char* end = timestep + std::strlen(timestep);
        const auto parsed = std::from_chars(timestep, end, time);
        if (parsed.ec != std::errc() || parsed.ptr != end || !std::isfinite(time))
            throw fileError(file_, "malformed ParaView collection: timestep '" + std::string(timestep) +
                                       "' is not a number");
        if (time <= upTo) add(time, relative);
    }
}

void PvdSeries::add(double time, const std::string& relativeFile)
{
    if (!std::isfinite(time)) throw fileError(file_, "cannot add non-finite time " + formatTime(time));
    const auto at = std::lower_bound(entries_.begin(), entries_.end(), time,
                                     [](const auto& entry, double t) { return entry.first < t; });
    if (at != entries_.end() && at->first == time)
        at->second = relativeFile;
    else
        entries_.insert(at, {time, relativeFile});
}

void PvdSeries::remove(double time)
{
    std::erase_if(entries_, [time](const auto& entry) { return entry.first == time; });
}

void PvdSeries::write() const
{
    std::ostringstream text;
    text << "<?xml version=\"1.0\"?>\n"
         << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         << "  <Collection>\n";
    for (const auto& [time, relative] : entries_)
        text << "    <DataSet timestep=\"" << formatTime(time) << "\" group=\"\" part=\"0\" file=\""
             << escapeXml(relative) << "\"/>\n";
    text << "  </Collection>\n"
         << "</VTKFile>\n";
    const std::string content = text.str();
    writeAtomically(file_, [&](const fs::path& tmp) {
        errno = 0;
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << content;
        out.close();
        if (!out)
            throw fileError(file_, "cannot write ParaView collection" +
                                       (errno != 0 ? ": " + systemErrorText(errno) : std::string()));
    });
}

}  // namespace spherule
