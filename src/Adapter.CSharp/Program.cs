using MMIAdapterCSharp.Hosting;

return await AdapterCommandLine.RunAsync(args).ConfigureAwait(false);
