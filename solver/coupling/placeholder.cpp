// SPDX-License-Identifier: GPL-3.0-or-later
// Placeholder translation unit until the coupling discipline lands; delete when real sources exist.
namespace telltale::coupling { void placeholder() {} }
