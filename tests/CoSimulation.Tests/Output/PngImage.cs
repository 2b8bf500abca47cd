using System.Buffers.Binary;
using System.IO.Compression;

namespace CoSimulation.Tests.Output;

/// <summary>A minimal PNG decoder (8-bit greyscale, RGB or RGBA, not interlaced: what Chromium writes), so the
/// screenshot test needs no native imaging library.</summary>
internal sealed class PngImage
{
    private PngImage(int width, int height, byte[] rgba)
    {
        Width = width;
        Height = height;
        Rgba = rgba;
    }

    public int Width { get; }

    public int Height { get; }

    public byte[] Rgba { get; }

    public (byte R, byte G, byte B) this[int x, int y]
    {
        get
        {
            var i = 4 * ((y * Width) + x);
            return (Rgba[i], Rgba[i + 1], Rgba[i + 2]);
        }
    }

    public static PngImage Load(string path)
    {
        var bytes = File.ReadAllBytes(path);
        ReadOnlySpan<byte> signature = [137, 80, 78, 71, 13, 10, 26, 10];
        if (!bytes.AsSpan(0, 8).SequenceEqual(signature))
        {
            throw new InvalidDataException($"{path} is not a PNG file.");
        }

        int width = 0, height = 0, bitDepth = 0, colourType = 0, interlace = 0;
        using var idat = new MemoryStream();
        for (var pos = 8; pos + 8 <= bytes.Length;)
        {
            var length = BinaryPrimitives.ReadInt32BigEndian(bytes.AsSpan(pos));
            var type = System.Text.Encoding.ASCII.GetString(bytes, pos + 4, 4);
            var chunk = bytes.AsSpan(pos + 8, length);
            if (string.Equals(type, "IHDR", StringComparison.Ordinal))
            {
                width = BinaryPrimitives.ReadInt32BigEndian(chunk);
                height = BinaryPrimitives.ReadInt32BigEndian(chunk[4..]);
                bitDepth = chunk[8];
                colourType = chunk[9];
                interlace = chunk[12];
            }
            else if (string.Equals(type, "IDAT", StringComparison.Ordinal))
            {
                idat.Write(chunk);
            }
            else if (string.Equals(type, "IEND", StringComparison.Ordinal))
            {
                break;
            }

            pos += 12 + length;
        }

        var channels = colourType switch { 0 => 1, 2 => 3, 4 => 2, 6 => 4, _ => 0 };
        if (bitDepth != 8 || channels == 0 || interlace != 0)
        {
            throw new NotSupportedException($"PNG colour type {colourType}, depth {bitDepth}, interlace {interlace} is not supported.");
        }

        idat.Position = 0;
        using var inflater = new ZLibStream(idat, CompressionMode.Decompress);
        using var raw = new MemoryStream();
        inflater.CopyTo(raw);
        var data = raw.ToArray();
        var stride = width * channels;
        var previous = new byte[stride];
        var current = new byte[stride];
        var rgba = new byte[width * height * 4];
        for (var y = 0; y < height; y++)
        {
            var offset = y * (stride + 1);
            var filter = data[offset];
            for (var i = 0; i < stride; i++)
            {
                int a = i >= channels ? current[i - channels] : 0;
                int b = previous[i];
                int c = i >= channels ? previous[i - channels] : 0;
                var x = data[offset + 1 + i];
                current[i] = filter switch
                {
                    0 => x,
                    1 => (byte)(x + a),
                    2 => (byte)(x + b),
                    3 => (byte)(x + ((a + b) / 2)),
                    4 => (byte)(x + Paeth(a, b, c)),
                    _ => throw new InvalidDataException($"Unknown PNG filter {filter}."),
                };
            }

            for (var px = 0; px < width; px++)
            {
                var o = 4 * ((y * width) + px);
                var s = px * channels;
                if (channels <= 2)
                {
                    rgba[o] = rgba[o + 1] = rgba[o + 2] = current[s];
                    rgba[o + 3] = channels == 2 ? current[s + 1] : (byte)255;
                }
                else
                {
                    rgba[o] = current[s];
                    rgba[o + 1] = current[s + 1];
                    rgba[o + 2] = current[s + 2];
                    rgba[o + 3] = channels == 4 ? current[s + 3] : (byte)255;
                }
            }

            (previous, current) = (current, previous);
        }

        return new PngImage(width, height, rgba);
    }

    private static int Paeth(int a, int b, int c)
    {
        var p = a + b - c;
        var pa = Math.Abs(p - a);
        var pb = Math.Abs(p - b);
        var pc = Math.Abs(p - c);
        return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
}
