#pragma once
// Template definitions of Dcel's attribute arrays (included by dcel.hpp). To be implemented.
