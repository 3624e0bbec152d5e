// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECOFFReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECOFFReader);

namespace
{
/// One whitespace-separated word of the input: [Begin, End).
struct Token
{
  const char* Begin;
  const char* End;
  size_t Size() const { return static_cast<size_t>(this->End - this->Begin); }
  bool Is(const char* text) const
  {
    const size_t n = std::strlen(text);
    return this->Size() == n && std::memcmp(this->Begin, text, n) == 0;
  }
};

/// Character classes of the line scanner.
enum CharClass : unsigned char
{
  Word = 0,
  Blank = 1,    // space, \t, \v, \f: separates tokens
  Newline = 2,  // \n, \r
  Comment = 3   // '#': the rest of the line is ignored
};

struct CharTable
{
  unsigned char Class[256];
  CharTable()
  {
    std::fill(std::begin(this->Class), std::end(this->Class), Word);
    for (unsigned char c : { ' ', '\t', '\v', '\f' })
    {
      this->Class[c] = Blank;
    }
    this->Class[static_cast<unsigned char>('\n')] = Newline;
    this->Class[static_cast<unsigned char>('\r')] = Newline;
    this->Class[static_cast<unsigned char>('#')] = Comment;
  }
};
const CharTable Classes;

/**
 * Splits [begin, end) into lines (\n, \r\n or \r) and lines into tokens, with
 * '#' comments removed. NextLine skips lines without tokens. Never reads
 * outside [begin, end).
 */
class LineScanner
{
public:
  LineScanner(const char* begin, const char* end)
    : Position(begin)
    , End(end)
  {
    if (end - begin >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0)
    {
      this->Position += 3; // UTF-8 byte order mark
    }
  }

  /// The tokens of the next line that has any; false at the end of the input.
  bool NextLine(std::vector<Token>& tokens)
  {
    tokens.clear();
    const char* p = this->Position;
    const char* const end = this->End;
    while (p < end)
    {
      ++this->Line;
      bool comment = false;
      while (p < end)
      {
        const unsigned char cls = Classes.Class[static_cast<unsigned char>(*p)];
        if (cls == Newline)
        {
          if (*p == '\r' && p + 1 < end && p[1] == '\n')
          {
            ++p;
          }
          ++p;
          break;
        }
        if (comment || cls == Blank)
        {
          ++p;
          continue;
        }
        if (cls == Comment)
        {
          comment = true;
          ++p;
          continue;
        }
        const char* start = p;
        while (p < end && Classes.Class[static_cast<unsigned char>(*p)] == Word)
        {
          ++p;
        }
        tokens.push_back(Token{ start, p });
      }
      if (!tokens.empty())
      {
        this->Position = p;
        return true;
      }
    }
    this->Position = p;
    return false;
  }

  /// 1-based number of the line NextLine last looked at.
  long long GetLine() const { return this->Line; }
  size_t Remaining() const { return static_cast<size_t>(this->End - this->Position); }
  const char* GetPosition() const { return this->Position; }

private:
  const char* Position;
  const char* End;
  long long Line = 0;
};

/// A token for an error message: at most 40 characters, unprintable bytes escaped.
std::string Quote(const Token& token)
{
  std::string out = "'";
  const size_t n = std::min<size_t>(token.Size(), 40);
  for (size_t i = 0; i < n; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token.Begin[i]);
    if (c >= 0x20 && c < 0x7f)
    {
      out += static_cast<char>(c);
    }
    else
    {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (token.Size() > n)
  {
    out += "...";
  }
  return out + "'";
}

bool ParseInteger(const Token& token, long long& value)
{
  const char* b = token.Begin;
  if (b < token.End && *b == '+')
  {
    ++b;
    if (b < token.End && *b == '-')
    {
      return false;
    }
  }
  const auto result = std::from_chars(b, token.End, value);
  return result.ec == std::errc() && result.ptr == token.End;
}

/// Whether a token is written as an integer (digits with an optional sign).
bool IsIntegerSyntax(const Token& token)
{
  const char* b = token.Begin;
  if (b < token.End && (*b == '+' || *b == '-'))
  {
    ++b;
  }
  if (b == token.End)
  {
    return false;
  }
  for (; b < token.End; ++b)
  {
    if (*b < '0' || *b > '9')
    {
      return false;
    }
  }
  return true;
}

/**
 * The value of a decimal number that from_chars reported out of range: +-inf
 * when its magnitude is too large, +-0 when too small. The token already
 * matched the floating-point syntax.
 */
double OutOfRangeValue(const char* b, const char* e)
{
  const bool negative = (b < e && *b == '-');
  if (b < e && (*b == '-' || *b == '+'))
  {
    ++b;
  }
  // Decimal exponent of the leading significant digit, roughly.
  long long magnitude = 0;
  bool seenDigit = false, afterPoint = false;
  for (; b < e && *b != 'e' && *b != 'E'; ++b)
  {
    if (*b == '.')
    {
      afterPoint = true;
    }
    else if (!seenDigit && *b == '0')
    {
      if (afterPoint)
      {
        --magnitude;
      }
    }
    else
    {
      seenDigit = true;
      if (!afterPoint)
      {
        ++magnitude;
      }
    }
  }
  if (b < e)
  {
    long long exponent = 0;
    const char* x = b + 1;
    if (x < e && *x == '+')
    {
      ++x;
    }
    const auto r = std::from_chars(x, e, exponent);
    if (r.ec == std::errc::result_out_of_range)
    {
      exponent = (x < e && *x == '-') ? -(1LL << 40) : (1LL << 40);
    }
    magnitude += std::max(-(1LL << 40), std::min(exponent, 1LL << 40));
  }
  const double value = magnitude > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return negative ? -value : value;
}

bool ParseDouble(const Token& token, double& value)
{
  const char* b = token.Begin;
  if (b < token.End && *b == '+')
  {
    ++b;
    if (b < token.End && *b == '-')
    {
      return false;
    }
  }
  const auto result = std::from_chars(b, token.End, value);
  if (result.ptr != token.End)
  {
    return false;
  }
  if (result.ec == std::errc::result_out_of_range)
  {
    value = OutOfRangeValue(b, token.End);
    return true;
  }
  return result.ec == std::errc();
}

/// Header keyword prefixes, `[ST][C][N][4][n]OFF`; any order, each once.
enum HeaderFlags
{
  HasTCoords = 1,
  HasColors = 2,
  HasNormals = 4,
  Homogeneous = 8,
  HasDimension = 16
};
struct HeaderPrefix
{
  const char* Text;
  int Flag;
};
const HeaderPrefix HeaderPrefixes[] = {
  { "ST", HasTCoords },
  { "C", HasColors },
  { "N", HasNormals },
  { "4", Homogeneous },
  { "n", HasDimension },
};

bool ParseKeyword(const Token& token, int& flags)
{
  flags = 0;
  if (token.Size() < 3 || std::memcmp(token.End - 3, "OFF", 3) != 0)
  {
    return false;
  }
  const char* p = token.Begin;
  const char* const stop = token.End - 3;
  while (p < stop)
  {
    bool matched = false;
    for (const HeaderPrefix& prefix : HeaderPrefixes)
    {
      const size_t n = std::strlen(prefix.Text);
      if (!(flags & prefix.Flag) && static_cast<size_t>(stop - p) >= n &&
        std::memcmp(p, prefix.Text, n) == 0)
      {
        flags |= prefix.Flag;
        p += n;
        matched = true;
        break;
      }
    }
    if (!matched)
    {
      return false;
    }
  }
  return true;
}

/// Geomview's default colour for faces without one in a file where others have one.
const unsigned char DefaultFaceColor[4] = { 170, 170, 170, 170 };

/**
 * Read 3 or 4 colour tokens into rgba (alpha 255 when absent). All integers:
 * 0..255; otherwise 0..1 scaled by 255. Values are clamped, NaN gives 0.
 */
bool ParseColor(const Token* tokens, int count, unsigned char rgba[4])
{
  bool integers = true;
  for (int i = 0; i < count; ++i)
  {
    integers = integers && IsIntegerSyntax(tokens[i]);
  }
  rgba[3] = 255;
  for (int i = 0; i < count; ++i)
  {
    double value;
    if (!ParseDouble(tokens[i], value))
    {
      return false;
    }
    if (!integers)
    {
      value *= 255.0;
    }
    value = std::round(value);
    rgba[i] = !(value > 0.0) ? 0 : (value >= 255.0 ? 255 : static_cast<unsigned char>(value));
  }
  return true;
}

/// Everything read from an OFF text, before it goes into a vtkPolyData.
struct OFFData
{
  std::string Keyword;
  int Flags = 0;
  long long NumberOfVertices = 0;
  long long NumberOfFaces = 0;
  std::vector<double> Points;
  std::vector<double> Normals;
  std::vector<double> TCoords;
  std::vector<unsigned char> PointColors; // RGBA per vertex
  bool PointAlpha = false;
  std::vector<vtkIdType> Offsets;
  std::vector<vtkIdType> Connectivity;
  std::vector<unsigned char> FaceColors; // RGBA per polygon, empty if no face has one
  bool FaceAlpha = false;
  std::vector<int> FaceColorIndex; // per polygon, empty if no face has one
  long long SkippedFaces = 0;
  long long FirstSkippedLine = 0;
  long long ExtraVertexValueLines = 0;
  long long FirstExtraValueLine = 0;
};

/**
 * The parser. Parse() returns false with Error set (and ErrorLine, 0 when the
 * error is not about one line). Progress(fraction) is called now and then and
 * returns false to stop (abort).
 */
class OFFParser
{
public:
  OFFParser(const char* begin, const char* end)
    : Scanner(begin, end)
    , Size(static_cast<size_t>(end - begin))
  {
  }

  template <typename ProgressFunction>
  bool Parse(OFFData& data, ProgressFunction&& progress, bool& aborted);

  std::string Error;
  long long ErrorLine = 0;

private:
  bool Fail(const std::string& message)
  {
    this->Error = message;
    this->ErrorLine = this->Scanner.GetLine();
    return false;
  }
  /// An error at the end of the input: "<expected>, found the end of the file (after line N)<rest>".
  bool FailAtEnd(const std::string& expected, const std::string& rest = std::string())
  {
    this->Error = expected + ", found the end of the file";
    if (this->Scanner.GetLine() > 0)
    {
      this->Error += " (after line " + std::to_string(this->Scanner.GetLine()) + ")";
    }
    this->Error += rest;
    this->ErrorLine = 0;
    return false;
  }
  bool ParseHeader(OFFData& data);
  /// The next header token, on this line or a later one.
  bool NextHeaderToken(Token& token);

  LineScanner Scanner;
  size_t Size;
  std::vector<Token> Tokens;
  size_t TokenIndex = 0;
};

bool OFFParser::NextHeaderToken(Token& token)
{
  while (this->TokenIndex >= this->Tokens.size())
  {
    this->TokenIndex = 0;
    if (!this->Scanner.NextLine(this->Tokens))
    {
      return false;
    }
  }
  token = this->Tokens[this->TokenIndex++];
  return true;
}

bool OFFParser::ParseHeader(OFFData& data)
{
  if (!this->Scanner.NextLine(this->Tokens))
  {
    this->Fail("expected an OFF header ([ST][C][N][4][n]OFF, then 'NVertices NFaces "
               "NEdges'), found an empty file (or only comments and blank lines)");
    this->ErrorLine = 0;
    return false;
  }
  const Token first = this->Tokens[0];
  long long ignored;
  if (ParseKeyword(first, data.Flags))
  {
    data.Keyword.assign(first.Begin, first.End);
    this->TokenIndex = 1;
  }
  else if (ParseInteger(first, ignored))
  {
    this->TokenIndex = 0; // no keyword (optional in Geomview): the counts come first
  }
  else
  {
    return this->Fail("expected an OFF header keyword ([ST][C][N][4][n]OFF), got " + Quote(first));
  }
  if (this->TokenIndex < this->Tokens.size() && this->Tokens[this->TokenIndex].Is("BINARY"))
  {
    return this->Fail("binary OFF is not supported (only ASCII OFF is)");
  }
  if (data.Flags & Homogeneous)
  {
    return this->Fail("header " + Quote(first) +
      ": 4D homogeneous vertices (the '4' prefix) are not supported, only 3D vertices are");
  }

  Token token;
  if (data.Flags & HasDimension)
  {
    long long dimension;
    if (!this->NextHeaderToken(token))
    {
      return this->FailAtEnd("expected the vertex dimension after the nOFF keyword");
    }
    if (!ParseInteger(token, dimension))
    {
      return this->Fail(
        "expected the vertex dimension (an integer) after the nOFF keyword, got " + Quote(token));
    }
    if (dimension != 3)
    {
      return this->Fail("nOFF dimension " + std::to_string(dimension) +
        " is not supported, only dimension 3 is");
    }
  }
  const char* names[2] = { "NVertices", "NFaces" };
  long long counts[2];
  for (int i = 0; i < 2; ++i)
  {
    if (!this->NextHeaderToken(token))
    {
      return this->FailAtEnd(
        "expected the counts 'NVertices NFaces [NEdges]'", std::string(" before ") + names[i]);
    }
    if (!ParseInteger(token, counts[i]) || counts[i] < 0)
    {
      return this->Fail(std::string("expected ") + names[i] +
        " (a non-negative integer) in the counts 'NVertices NFaces [NEdges]', got " + Quote(token));
    }
  }
  // Optional NEdges, only on the line of NFaces; nothing may follow it there.
  if (this->TokenIndex < this->Tokens.size())
  {
    const Token edges = this->Tokens[this->TokenIndex++];
    if (!ParseInteger(edges, ignored))
    {
      return this->Fail("expected NEdges (an integer) or the end of the line after "
                        "'NVertices NFaces', got " +
        Quote(edges));
    }
    if (this->TokenIndex < this->Tokens.size())
    {
      return this->Fail("expected the end of the line after 'NVertices NFaces NEdges', got " +
        Quote(this->Tokens[this->TokenIndex]));
    }
  }
  data.NumberOfVertices = counts[0];
  data.NumberOfFaces = counts[1];

  // Each value takes at least 2 bytes (a digit and a separator), each face at
  // least 2 ("0\n"): counts the remaining bytes cannot hold are refused now,
  // before anything is allocated from them.
  const unsigned long long remaining = this->Scanner.Remaining() + 1;
  const unsigned long long valuesPerVertex = 3 + ((data.Flags & HasNormals) ? 3 : 0) +
    ((data.Flags & HasColors) ? 3 : 0) + ((data.Flags & HasTCoords) ? 2 : 0);
  const unsigned long long nv = static_cast<unsigned long long>(counts[0]);
  const unsigned long long nf = static_cast<unsigned long long>(counts[1]);
  if (nv > remaining / (2 * valuesPerVertex) || nf > remaining / 2 ||
    nv * 2 * valuesPerVertex + nf * 2 > remaining)
  {
    return this->Fail("the counts announce " + std::to_string(counts[0]) + " vertices and " +
      std::to_string(counts[1]) + " faces but only " + std::to_string(remaining - 1) +
      " bytes follow, too few to hold them");
  }
  return true;
}

template <typename ProgressFunction>
bool OFFParser::Parse(OFFData& data, ProgressFunction&& progress, bool& aborted)
{
  aborted = false;
  if (!this->ParseHeader(data))
  {
    return false;
  }
  const bool normals = (data.Flags & HasNormals) != 0;
  const bool colors = (data.Flags & HasColors) != 0;
  const bool tcoords = (data.Flags & HasTCoords) != 0;
  const long long nv = data.NumberOfVertices;
  const long long nf = data.NumberOfFaces;
  // The header check bounds nv and nf by the input size.
  data.Points.reserve(static_cast<size_t>(3 * nv));
  if (normals)
  {
    data.Normals.reserve(static_cast<size_t>(3 * nv));
  }
  if (colors)
  {
    data.PointColors.reserve(static_cast<size_t>(4 * nv));
  }
  if (tcoords)
  {
    data.TCoords.reserve(static_cast<size_t>(2 * nv));
  }
  const int base = 3 + (normals ? 3 : 0); // values before the colour
  const int required = base + (colors ? 3 : 0) + (tcoords ? 2 : 0);
  const char* layout = normals
    ? (colors ? (tcoords ? "x y z nx ny nz r g b [a] s t" : "x y z nx ny nz r g b [a]")
              : (tcoords ? "x y z nx ny nz s t" : "x y z nx ny nz"))
    : (colors ? (tcoords ? "x y z r g b [a] s t" : "x y z r g b [a]")
              : (tcoords ? "x y z s t" : "x y z"));
  const long long progressStride = 1 << 16;
  const double total = static_cast<double>(nv + nf) + 1.0;
  std::vector<Token>& tokens = this->Tokens;

  for (long long v = 0; v < nv; ++v)
  {
    if (v % progressStride == progressStride - 1 && !progress(static_cast<double>(v) / total))
    {
      aborted = true;
      return false;
    }
    if (!this->Scanner.NextLine(tokens))
    {
      return this->FailAtEnd("expected vertex " + std::to_string(v) + " of " +
        std::to_string(nv) + " ('" + layout + "')");
    }
    const long long n = static_cast<long long>(tokens.size());
    if (n < required)
    {
      return this->Fail("vertex " + std::to_string(v) + ": expected " + std::to_string(required) +
        " values '" + layout + "', found " + std::to_string(n));
    }
    double value;
    for (int i = 0; i < base; ++i)
    {
      if (!ParseDouble(tokens[i], value))
      {
        return this->Fail("vertex " + std::to_string(v) + ": expected a number, got " +
          Quote(tokens[i]) + " (value " + std::to_string(i + 1) + " of '" + layout + "')");
      }
      (i < 3 ? data.Points : data.Normals).push_back(value);
    }
    int next = base;
    if (colors)
    {
      const long long count = n - required + 3;
      if (count != 3 && count != 4)
      {
        return this->Fail("vertex " + std::to_string(v) + ": expected 3 or 4 colour values in '" +
          layout + "', found " + std::to_string(count) + " (the line has " + std::to_string(n) +
          " values)");
      }
      unsigned char rgba[4];
      if (!ParseColor(&tokens[base], static_cast<int>(count), rgba))
      {
        return this->Fail("vertex " + std::to_string(v) + ": expected a colour value, got " +
          Quote(tokens[base]) + "...");
      }
      data.PointAlpha = data.PointAlpha || count == 4;
      data.PointColors.insert(data.PointColors.end(), rgba, rgba + 4);
      next += static_cast<int>(count);
    }
    else if (n > required)
    {
      if (data.ExtraVertexValueLines++ == 0)
      {
        data.FirstExtraValueLine = this->Scanner.GetLine();
      }
    }
    if (tcoords)
    {
      for (int i = next; i < next + 2; ++i)
      {
        if (!ParseDouble(tokens[i], value))
        {
          return this->Fail("vertex " + std::to_string(v) +
            ": expected a texture coordinate, got " + Quote(tokens[i]));
        }
        data.TCoords.push_back(value);
      }
    }
  }

  data.Offsets.reserve(static_cast<size_t>(nf + 1));
  data.Offsets.push_back(0);
  data.Connectivity.reserve(
    static_cast<size_t>(std::min<long long>(3 * nf, static_cast<long long>(this->Size / 2))));
  for (long long f = 0; f < nf; ++f)
  {
    if (f % progressStride == progressStride - 1 && !progress(static_cast<double>(nv + f) / total))
    {
      aborted = true;
      return false;
    }
    if (!this->Scanner.NextLine(tokens))
    {
      return this->FailAtEnd("expected face " + std::to_string(f) + " of " + std::to_string(nf) +
        " ('k i1 ... ik [colour]')");
    }
    long long k;
    if (!ParseInteger(tokens[0], k) || k < 0)
    {
      return this->Fail("face " + std::to_string(f) +
        ": expected its number of vertices (a non-negative integer), got " + Quote(tokens[0]));
    }
    const long long available = static_cast<long long>(tokens.size()) - 1;
    if (k > available)
    {
      return this->Fail("face " + std::to_string(f) + ": expected " + std::to_string(k) +
        " vertex indices on its line, found " + std::to_string(available));
    }
    const size_t start = data.Connectivity.size();
    for (long long j = 1; j <= k; ++j)
    {
      long long index;
      if (!ParseInteger(tokens[j], index))
      {
        data.Connectivity.resize(start);
        return this->Fail("face " + std::to_string(f) + ": expected a vertex index, got " +
          Quote(tokens[j]));
      }
      if (index < 0 || index >= nv)
      {
        data.Connectivity.resize(start);
        return this->Fail("face " + std::to_string(f) + ": vertex index " + std::to_string(index) +
          " is out of range [0, " + std::to_string(nv) + ")");
      }
      data.Connectivity.push_back(static_cast<vtkIdType>(index));
    }
    const long long extra = available - k;
    const Token* colorTokens = tokens.data() + 1 + k;
    unsigned char rgba[4];
    long long colorIndex = -1;
    if (extra == 1)
    {
      if (!ParseInteger(colorTokens[0], colorIndex) || colorIndex < 0 ||
        colorIndex > std::numeric_limits<int>::max())
      {
        return this->Fail("face " + std::to_string(f) +
          ": expected a colormap index (a non-negative integer) or 3 or 4 colour values after "
          "the vertex indices, got " +
          Quote(colorTokens[0]));
      }
    }
    else if (extra == 3 || extra == 4)
    {
      if (!ParseColor(colorTokens, static_cast<int>(extra), rgba))
      {
        return this->Fail("face " + std::to_string(f) + ": expected colour values, got " +
          Quote(colorTokens[0]) + " " + Quote(colorTokens[1]) + " " + Quote(colorTokens[2]) +
          (extra == 4 ? " " + Quote(colorTokens[3]) : std::string()));
      }
    }
    else if (extra != 0)
    {
      return this->Fail("face " + std::to_string(f) + ": expected 0, 1, 3 or 4 colour values "
                        "after its " + std::to_string(k) + " vertex indices, found " +
        std::to_string(extra));
    }
    if (k < 3)
    {
      data.Connectivity.resize(start);
      if (data.SkippedFaces++ == 0)
      {
        data.FirstSkippedLine = this->Scanner.GetLine();
      }
      continue;
    }
    const size_t polygon = data.Offsets.size() - 1; // index of this output cell
    data.Offsets.push_back(static_cast<vtkIdType>(data.Connectivity.size()));
    if (extra >= 3)
    {
      if (data.FaceColors.empty())
      {
        data.FaceColors.reserve(4 * static_cast<size_t>(nf));
        for (size_t i = 0; i < polygon; ++i)
        {
          data.FaceColors.insert(data.FaceColors.end(), DefaultFaceColor, DefaultFaceColor + 4);
        }
      }
      data.FaceAlpha = data.FaceAlpha || extra == 4;
      data.FaceColors.insert(data.FaceColors.end(), rgba, rgba + 4);
    }
    else if (!data.FaceColors.empty())
    {
      data.FaceColors.insert(data.FaceColors.end(), DefaultFaceColor, DefaultFaceColor + 4);
    }
    if (extra == 1)
    {
      if (data.FaceColorIndex.empty())
      {
        data.FaceColorIndex.reserve(static_cast<size_t>(nf));
        data.FaceColorIndex.resize(polygon, -1);
      }
      data.FaceColorIndex.push_back(static_cast<int>(colorIndex));
    }
    else if (!data.FaceColorIndex.empty())
    {
      data.FaceColorIndex.push_back(-1);
    }
  }
  return true;
}

template <typename ArrayT, typename ValueT>
vtkSmartPointer<ArrayT> MakeArray(const char* name, int components, const std::vector<ValueT>& values)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  if (!values.empty())
  {
    std::memcpy(array->GetPointer(0), values.data(), values.size() * sizeof(ValueT));
  }
  return array;
}

/// An RGBA buffer as an RGB or RGBA unsigned char array.
vtkSmartPointer<vtkUnsignedCharArray> MakeColors(
  const std::vector<unsigned char>& rgba, bool alpha)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName("Colors");
  const int components = alpha ? 4 : 3;
  const vtkIdType n = static_cast<vtkIdType>(rgba.size() / 4);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(n);
  unsigned char* out = array->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      out[i * components + c] = rgba[4 * i + c];
    }
  }
  return array;
}
} // namespace

//------------------------------------------------------------------------------
vtkDECOFFReader::vtkDECOFFReader() = default;

//------------------------------------------------------------------------------
vtkDECOFFReader::~vtkDECOFFReader() = default;

//------------------------------------------------------------------------------
int vtkDECOFFReader::CanReadFile(const char* filename)
{
  const std::string head = ReadFileHead(filename, 1 << 16);
  LineScanner scanner(head.data(), head.data() + head.size());
  std::vector<Token> tokens;
  int flags;
  return !head.empty() && scanner.NextLine(tokens) && ParseKeyword(tokens[0], flags) ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkDECMeshReader::ReadStatus vtkDECOFFReader::ReadMesh(
  const std::string& text, const std::string& source, vtkPolyData* output)
{
  OFFData data;
  OFFParser parser(text.data(), text.data() + text.size());
  bool aborted = false;
  auto progress = [this](double fraction) { return this->ParseProgress(fraction); };
  if (!parser.Parse(data, progress, aborted))
  {
    if (aborted)
    {
      return ReadStatus::Aborted;
    }
    if (parser.ErrorLine > 0)
    {
      vtkErrorMacro(<< source << ", line " << parser.ErrorLine << ": " << parser.Error);
    }
    else
    {
      vtkErrorMacro(<< source << ": " << parser.Error);
    }
    return ReadStatus::Failed;
  }
  this->ReleaseBytes();

  vtkNew<vtkPoints> points;
  points->SetData(MakeArray<vtkDoubleArray>("Points", 3, data.Points));
  data.Points = std::vector<double>();
  output->SetPoints(points);

  auto offsets = MakeArray<vtkIdTypeArray>("Offsets", 1, data.Offsets);
  auto connectivity = MakeArray<vtkIdTypeArray>("Connectivity", 1, data.Connectivity);
  data.Offsets = std::vector<vtkIdType>();
  data.Connectivity = std::vector<vtkIdType>();
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);

  vtkPointData* pd = output->GetPointData();
  if (data.Flags & HasNormals)
  {
    pd->SetNormals(MakeArray<vtkDoubleArray>("Normals", 3, data.Normals));
  }
  if (data.Flags & HasColors)
  {
    pd->SetScalars(MakeColors(data.PointColors, data.PointAlpha));
  }
  if (data.Flags & HasTCoords)
  {
    pd->SetTCoords(MakeArray<vtkDoubleArray>("TextureCoordinates", 2, data.TCoords));
  }
  vtkCellData* cd = output->GetCellData();
  if (!data.FaceColors.empty())
  {
    cd->SetScalars(MakeColors(data.FaceColors, data.FaceAlpha));
  }
  if (!data.FaceColorIndex.empty())
  {
    cd->AddArray(MakeArray<vtkIntArray>("ColorMapIndex", 1, data.FaceColorIndex));
  }
  vtkNew<vtkStringArray> header;
  header->SetName("OFFHeader");
  header->InsertNextValue(data.Keyword);
  output->GetFieldData()->AddArray(header);

  if (data.SkippedFaces > 0)
  {
    vtkWarningMacro(<< source << ": skipped " << data.SkippedFaces
                           << " faces with fewer than 3 vertices (first at line "
                           << data.FirstSkippedLine
                           << "); cell ids differ from face numbers after it");
  }
  if (data.ExtraVertexValueLines > 0)
  {
    vtkWarningMacro(<< source << ": ignored extra values at the end of "
                           << data.ExtraVertexValueLines << " vertex lines (first at line "
                           << data.FirstExtraValueLine << "): the header keyword '"
                           << data.Keyword << "' announces fewer values per vertex");
  }
  return ReadStatus::Done;
}

//------------------------------------------------------------------------------
void vtkDECOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
