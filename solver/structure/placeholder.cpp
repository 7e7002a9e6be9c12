// SPDX-License-Identifier: GPL-3.0-or-later
// Placeholder translation unit until the structure discipline lands; delete when real sources exist.
namespace telltale::structure { void placeholder() {} }
