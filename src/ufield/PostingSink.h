// Posts what an uField engine returned through the app's Notify(), with its source aux.
#pragma once

#include "CMOOSApp.h"
#include "Posting.h"

void notifyPostings(CMOOSApp& app, const Postings& posts);
