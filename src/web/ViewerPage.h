// pMarineViewer's page (src/web/assets/index.html) as another viewer serves it: under its own
// title, with what it adds at the end of the head (styles) and of the body (scripts).
#pragma once

#include <string>

std::string viewerPage(const std::string& title, const std::string& head_end,
                       const std::string& body_end);
