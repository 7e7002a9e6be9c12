// SPDX-License-Identifier: GPL-3.0-or-later
// Placeholder translation unit until the geometry discipline lands; delete when real sources exist.
namespace telltale::geometry { void placeholder() {} }
