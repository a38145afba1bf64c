#include "io/WriteFailure.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>

#include <vtkErrorCode.h>

namespace spherule {

// The unit test spells these two without VTK's header.
static_assert(vtkErrorCode::OutOfDiskSpaceError == 20007 && vtkErrorCode::UnknownError == 20008);

std::string systemErrorText(int errnoValue)
{
    std::string text = std::strerror(errnoValue);
    if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    return text;
}

std::string vtkWriteFailure(unsigned long vtkErrorCode, const std::string& vtkMessage, int errnoValue)
{
    if (vtkErrorCode == vtkErrorCode::OutOfDiskSpaceError || errnoValue == ENOSPC) return systemErrorText(ENOSPC);
    // Below FirstVTKErrorCode VTK's code is the errno of a failed system call (GetLastSystemError).
    if (vtkErrorCode != vtkErrorCode::NoError && vtkErrorCode < vtkErrorCode::FirstVTKErrorCode)
        return systemErrorText(static_cast<int>(vtkErrorCode));
    if (!vtkMessage.empty()) return vtkMessage;
    if (errnoValue != 0) return systemErrorText(errnoValue);
    if (vtkErrorCode != vtkErrorCode::NoError) return "VTK error code " + std::to_string(vtkErrorCode);
    return "unknown VTK error";
}

}  // namespace spherule
