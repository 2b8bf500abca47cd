using System.Globalization;

namespace MMICSharp.Skeleton.Bvh;

/// <summary>Reads the Biovision hierarchy (BVH) text format: <c>HIERARCHY</c> with <c>ROOT</c>/<c>JOINT</c>/<c>End Site</c>
/// blocks, then <c>MOTION</c> with <c>Frames:</c>, <c>Frame Time:</c> and one line of values per frame.</summary>
/// <remarks>Tokens may be split across lines in any way (the format is white-space separated); numbers use the invariant
/// culture. A joint may declare <c>CHANNELS 0</c>.</remarks>
public static class BvhReader
{
    /// <summary>Reads a BVH file.</summary>
    /// <param name="path">The file path.</param>
    /// <returns>The document.</returns>
    /// <exception cref="BvhFormatException">The text is not valid BVH.</exception>
    public static BvhDocument ReadFile(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        return Parse(File.ReadAllText(path), Path.GetFileName(path));
    }

    /// <summary>Parses BVH text.</summary>
    /// <param name="text">The text.</param>
    /// <param name="sourceName">A name for error messages.</param>
    /// <returns>The document.</returns>
    /// <exception cref="BvhFormatException">The text is not valid BVH.</exception>
    public static BvhDocument Parse(string text, string sourceName = "BVH text")
    {
        ArgumentNullException.ThrowIfNull(text);
        var tokens = new Tokens(text, sourceName);
        tokens.Expect("HIERARCHY");
        tokens.Expect("ROOT");
        var root = ReadJoint(tokens);
        tokens.Expect("MOTION");
        tokens.Expect("Frames:");
        var frameCount = tokens.Int();
        tokens.Expect("Frame");
        tokens.Expect("Time:");
        var frameTime = tokens.Number();
        if (!(frameTime > 0))
        {
            throw tokens.Error($"the frame time {frameTime} is not positive");
        }

        var document = new BvhDocument(root, frameTime);
        var channels = document.ChannelCount;
        for (var f = 0; f < frameCount; f++)
        {
            var values = new double[channels];
            for (var c = 0; c < channels; c++)
            {
                values[c] = tokens.Number();
            }

            document.Frames.Add(values);
        }

        if (!tokens.AtEnd)
        {
            throw tokens.Error($"more values than {frameCount} frames of {channels} channels");
        }

        return document;
    }

    private static BvhJoint ReadJoint(Tokens tokens)
    {
        var name = tokens.Next("a joint name");
        tokens.Expect("{");
        tokens.Expect("OFFSET");
        var offset = new BvhVector(tokens.Number(), tokens.Number(), tokens.Number());
        tokens.Expect("CHANNELS");
        var count = tokens.Int();
        var channels = new List<BvhChannel>(count);
        for (var i = 0; i < count; i++)
        {
            var token = tokens.Next("a channel name");
            if (!Enum.TryParse<BvhChannel>(token, ignoreCase: true, out var channel) || int.TryParse(token, System.Globalization.NumberStyles.Integer, System.Globalization.CultureInfo.InvariantCulture, out _))
            {
                throw tokens.Error($"'{token}' is not a BVH channel");
            }

            channels.Add(channel);
        }

        var joint = new BvhJoint(name, offset, channels);
        while (true)
        {
            var token = tokens.Next("JOINT, End Site or }");
            if (string.Equals(token, "}", StringComparison.Ordinal))
            {
                return joint;
            }

            if (string.Equals(token, "JOINT", StringComparison.Ordinal))
            {
                joint.Children.Add(ReadJoint(tokens));
            }
            else if (string.Equals(token, "End", StringComparison.Ordinal))
            {
                tokens.Expect("Site");
                tokens.Expect("{");
                tokens.Expect("OFFSET");
                joint.EndSite = new BvhVector(tokens.Number(), tokens.Number(), tokens.Number());
                tokens.Expect("}");
            }
            else
            {
                throw tokens.Error($"expected JOINT, End Site or }} but found '{token}'");
            }
        }
    }

    private sealed class Tokens
    {
        private readonly string _text;
        private readonly string _source;
        private int _pos;
        private int _line = 1;

        public Tokens(string text, string source)
        {
            _text = text;
            _source = source;
        }

        public bool AtEnd
        {
            get
            {
                SkipSpace();
                return _pos >= _text.Length;
            }
        }

        public string Next(string what)
        {
            SkipSpace();
            if (_pos >= _text.Length)
            {
                throw Error($"the text ends where {what} was expected");
            }

            var start = _pos;
            while (_pos < _text.Length && !char.IsWhiteSpace(_text[_pos]))
            {
                _pos++;
            }

            return _text[start.._pos];
        }

        public void Expect(string keyword)
        {
            var token = Next(keyword);
            if (!string.Equals(token, keyword, StringComparison.OrdinalIgnoreCase))
            {
                throw Error($"expected '{keyword}' but found '{token}'");
            }
        }

        public double Number()
        {
            var token = Next("a number");
            if (!double.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out var value))
            {
                throw Error($"'{token}' is not a number");
            }

            return value;
        }

        public int Int()
        {
            var token = Next("a count");
            if (!int.TryParse(token, NumberStyles.None, CultureInfo.InvariantCulture, out var value))
            {
                throw Error($"'{token}' is not a non-negative integer");
            }

            return value;
        }

        public BvhFormatException Error(string message) => new($"{_source}, line {_line}: {message}.");

        private void SkipSpace()
        {
            while (_pos < _text.Length && char.IsWhiteSpace(_text[_pos]))
            {
                if (_text[_pos] == '\n')
                {
                    _line++;
                }

                _pos++;
            }
        }
    }
}
